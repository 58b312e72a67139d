#include <bbx/sim/offline_run.hpp>

#include <cmath>

#include <bbx/imu/decode.hpp>
#include <bbx/sim/device_model.hpp>
#include <bbx/sim/trajectory.hpp>

namespace bbx::sim {

SimResult simulate(const Scenario& scenario, std::uint64_t seed) {
  DeviceModel sim(scenario, seed);
  SimResult r;
  const SensorConfig& c = scenario.sensor;
  r.mpu_config = MpuConfig::from_codes(c.accel_fs_code, c.gyro_fs_code, c.dlpf_code,
                                       c.accel_dlpf_code, c.smplrt_div);
  r.mag_config.cntl1 = static_cast<std::uint8_t>((c.mag_output_bits == 16 ? 0x10 : 0x00) | (c.mag_mode & 0x0F));
  r.mag_config.astc = 0;
  sim.set_mpu_config(r.mpu_config);
  sim.preset_mag_config(r.mag_config);  // configured before acquisition: data ready at t = 0
  r.errors = scenario.errors;
  r.crashes = sim.trajectory().crashes();
  r.nmea = sim.nmea();
  r.events = scenario.events;

  bbx::imu::ScaleCodes codes{c.accel_fs_code, c.gyro_fs_code, c.mag_output_bits, {}};
  for (std::size_t i = 0; i < 3; ++i) codes.mag_asa[i] = scenario.errors.mag.asa[i];
  const bbx::imu::Scales scales = bbx::imu::scales_from_codes(codes);
  const std::int64_t div = r.mpu_config.tick_divider();
  const auto last_k = static_cast<std::int64_t>(std::floor(sim.duration_s() * 1000.0 + 1e-6));
  for (std::int64_t k = 0; k <= last_k; k += div) {
    const double t = static_cast<double>(k) * 1e-3;
    sim.advance_to(t);
    TickRegisters tr;
    tr.mpu = sim.mpu_sample(r.mpu_config);
    tr.mag = sim.mag_sample(r.mag_config);
    sim.mag_data_read();
    bbx::imu::ImuSample s;
    s.index = static_cast<std::uint32_t>(tr.mpu.tick);
    s.t_s = t;
    s.accel_raw.xyz = tr.mpu.accel_raw;
    s.gyro_raw.xyz = tr.mpu.gyro_raw;
    s.mag_raw.xyz = tr.mag.h_raw;
    bbx::imu::decode(s, scales, bbx::imu::MagStatus{tr.mag.st1(), tr.mag.st2()});
    r.samples.push_back(s);
    r.registers.push_back(tr);
    r.truth.push_back(sim.truth());
    r.gyro_bias_rads.push_back(sim.gyro_bias_now_rads());
    r.accel_offset_mps2.push_back(sim.accel_offset_now_mps2());
  }
  return r;
}

std::vector<TruthState> truth_at_rate(const Scenario& scenario, double rate_hz) {
  const Trajectory traj(scenario);
  std::vector<TruthState> out;
  const auto n = static_cast<std::int64_t>(std::floor(traj.duration_s() * rate_hz + 1e-9));
  out.reserve(static_cast<std::size_t>(n + 1));
  for (std::int64_t k = 0; k <= n; ++k) out.push_back(traj.at(static_cast<double>(k) / rate_hz));
  return out;
}

}  // namespace bbx::sim
