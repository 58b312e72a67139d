#include <bbx/calib/gyro_fit.hpp>

#include <cmath>
#include <stdexcept>

#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>

namespace bbx::calib {

std::vector<std::string> GyroBiasParams::validate() const {
  std::vector<std::string> errors = detector.validate();
  if (min_samples < 2) errors.emplace_back("min_samples must be >= 2");
  if (!(max_std_dps > 0.0)) errors.emplace_back("max_std_dps must be > 0");
  if (!(max_moving_fraction >= 0.0 && max_moving_fraction <= 1.0)) {
    errors.emplace_back("max_moving_fraction must be in [0, 1]");
  }
  return errors;
}

namespace {

constexpr double deg_per_rad = 1.0 / imu::rad_per_deg;

void check_inputs(std::span<const Eigen::Vector3d> gyro, std::span<const Eigen::Vector3d> accel,
                  const GyroBiasParams& params) {
  if (const auto errors = params.validate(); !errors.empty()) {
    throw std::invalid_argument("GyroBiasParams: " + errors.front());
  }
  if (!accel.empty() && accel.size() != gyro.size()) {
    throw std::invalid_argument("gyro bias: gyro and accel sample counts differ");
  }
}

// Mean and standard deviation of the selected samples.
GyroBiasResult mean_and_std(std::span<const Eigen::Vector3d> gyro, const std::vector<bool>& use) {
  GyroBiasResult r;
  for (std::size_t i = 0; i < gyro.size(); ++i) {
    if (!use[i]) continue;
    r.bias_rads += gyro[i];
    ++r.samples_used;
  }
  if (r.samples_used == 0) return r;
  r.bias_rads /= static_cast<double>(r.samples_used);
  Eigen::Vector3d ss = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < gyro.size(); ++i) {
    if (!use[i]) continue;
    const Eigen::Vector3d d = gyro[i] - r.bias_rads;
    ss += d.cwiseProduct(d);
  }
  if (r.samples_used > 1) {
    r.std_rads = (ss / static_cast<double>(r.samples_used - 1)).cwiseSqrt();
  }
  return r;
}

void fill_report(GyroBiasResult& r, const StaticDetection& det, std::size_t total,
                 const GyroBiasParams& params, const char* method) {
  r.report.method = method;
  r.report.model = "bias";
  const double n = static_cast<double>(r.samples_used);
  const Eigen::Vector3d sem_dps = r.std_rads * deg_per_rad / std::sqrt(std::max(n, 1.0));
  r.report.quality["samples_used"] = n;
  r.report.quality["samples_total"] = static_cast<double>(total);
  r.report.quality["std_max_dps"] = r.std_rads.maxCoeff() * deg_per_rad;
  r.report.quality["bias_standard_error_max_dps"] = sem_dps.maxCoeff();
  r.report.quality["moving_samples"] = static_cast<double>(det.moving_samples);
  r.report.quality["static_intervals"] = static_cast<double>(det.intervals.size());
  r.report.gates.push_back(gate_at_least(
      "gyro.samples", n, static_cast<double>(params.min_samples), "samples",
      "record a longer static capture (the thesis used 1000 samples = 10 s at 100 Hz)"));
  r.report.gates.push_back(gate_at_most(
      "gyro.noise", r.std_rads.maxCoeff() * deg_per_rad, params.max_std_dps, "dps",
      "the capture is not static (vibration or motion): repeat it with the device still"));
}

// Validates the inputs and runs the static detector; without accel, the gyro itself stands in
// for both detector channels.
StaticDetection checked_detection(std::span<const Eigen::Vector3d> gyro_rads,
                                  std::span<const Eigen::Vector3d> accel_mps2,
                                  const GyroBiasParams& params) {
  check_inputs(gyro_rads, accel_mps2, params);
  return detect_static_intervals(gyro_rads, accel_mps2.empty() ? gyro_rads : accel_mps2,
                                 params.detector);
}

}  // namespace

GyroBiasResult fit_gyro_bias(std::span<const Eigen::Vector3d> gyro_rads,
                             std::span<const Eigen::Vector3d> accel_mps2,
                             const GyroBiasParams& params) {
  const StaticDetection det = checked_detection(gyro_rads, accel_mps2, params);
  GyroBiasResult r = mean_and_std(gyro_rads, std::vector<bool>(gyro_rads.size(), true));
  fill_report(r, det, gyro_rads.size(), params, "mean");
  const double moving_fraction =
      gyro_rads.empty() ? 0.0
                        : static_cast<double>(det.moving_samples) /
                              static_cast<double>(gyro_rads.size());
  r.report.gates.push_back(gate_at_most(
      "gyro.motion", moving_fraction, params.max_moving_fraction, "fraction",
      "motion was detected during the supposedly static capture: repeat it, or use "
      "--method static-intervals to average only the static parts"));
  return r;
}

GyroBiasResult fit_gyro_bias_static_intervals(std::span<const Eigen::Vector3d> gyro_rads,
                                              std::span<const Eigen::Vector3d> accel_mps2,
                                              const GyroBiasParams& params) {
  const StaticDetection det = checked_detection(gyro_rads, accel_mps2, params);
  std::vector<bool> use(gyro_rads.size(), false);
  for (const StaticInterval& iv : det.intervals) {
    for (std::size_t k = iv.begin; k < iv.end; ++k) use[k] = true;
  }
  GyroBiasResult r = mean_and_std(gyro_rads, use);
  fill_report(r, det, gyro_rads.size(), params, "static_intervals");
  return r;
}

}  // namespace bbx::calib
