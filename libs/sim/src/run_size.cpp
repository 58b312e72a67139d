#include <bbx/sim/run_size.hpp>

#include <cmath>

#include <fmt/format.h>

#include <bbx/sim/offline_run.hpp>

namespace bbx::sim {

namespace {
constexpr double internal_rate_hz = 1000.0;  // MPU-9250 internal sample rate with the DLPF on
// Kept per tick: truth, decoded sample, registers, bias and offset; plus the CSV text lines.
constexpr double bytes_per_tick = static_cast<double>(sizeof(TruthState) + sizeof(imu::ImuSample) +
                                                      sizeof(TickRegisters) + 2 * sizeof(Eigen::Vector3d)) +
                                  512.0;
}  // namespace

RunSize estimate_run_size(const Scenario& scenario, const RunSizeParams& p) {
  RunSize r;
  r.duration_s = scenario.duration_s();
  r.internal_samples = r.duration_s * internal_rate_hz;
  r.ticks = r.internal_samples / (1.0 + std::max(0, scenario.sensor.smplrt_div));
  r.bytes = r.ticks * bytes_per_tick;
  if (p.internal_truth) r.bytes += r.internal_samples * (sizeof(TruthState) + 256.0);
  return r;
}

std::string run_size_problem(const Scenario& scenario, const RunSizeParams& p) {
  const RunSize r = estimate_run_size(scenario, p);
  if (std::isfinite(r.bytes) && r.bytes <= p.max_bytes) return {};
  return fmt::format("the run of {:.6g} s ({:.3g} samples) needs about {:.3g} bytes, more than the "
                     "limit of {:.3g} bytes; shorten the scenario",
                     r.duration_s, r.ticks, r.bytes, p.max_bytes);
}

}  // namespace bbx::sim
