#include <bbx/sim/simulate.hpp>

#include <cmath>

#include <bbx/parse/scales.hpp>
#include <bbx/sim/simulation.hpp>
#include <bbx/sim/trajectory.hpp>

namespace bbx::sim {

namespace {

Eigen::Vector3d to_vec(const std::array<std::int16_t, 3>& a) {
  return {static_cast<double>(a[0]), static_cast<double>(a[1]), static_cast<double>(a[2])};
}

bool at_limit(const std::array<std::int16_t, 3>& a) {
  for (const std::int16_t v : a) {
    if (v == 32767 || v == -32768) return true;
  }
  return false;
}

}  // namespace

SimResult simulate(const Scenario& scenario, std::uint64_t seed) {
  Simulation sim(scenario, seed);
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

  const double g_lsb = *bbx::parse::gyro_lsb_per_dps(c.gyro_fs_code);
  const double a_lsb = *bbx::parse::accel_lsb_per_g(c.accel_fs_code);
  const double m_res = *bbx::parse::mag_uT_per_lsb(c.mag_output_bits);
  Eigen::Vector3d asa_factor;
  for (std::size_t i = 0; i < 3; ++i) {
    asa_factor(static_cast<Eigen::Index>(i)) = bbx::parse::mag_asa_factor(scenario.errors.mag.asa[i]);
  }
  const std::int64_t div = r.mpu_config.tick_divider();
  const auto last_k = static_cast<std::int64_t>(std::floor(sim.duration_s() * 1000.0 + 1e-6));
  for (std::int64_t k = 0; k <= last_k; k += div) {
    const double t = static_cast<double>(k) * 1e-3;
    sim.advance_to(t);
    TickRegisters tr;
    tr.mpu = sim.mpu_sample(r.mpu_config);
    tr.mag = sim.mag_sample(r.mag_config);
    sim.mag_data_read();
    bbx::parse::ImuSample s;
    s.index = static_cast<std::uint32_t>(tr.mpu.tick);
    s.t_s = t;
    s.accel_raw.xyz = tr.mpu.accel_raw;
    s.gyro_raw.xyz = tr.mpu.gyro_raw;
    s.mag_raw.xyz = tr.mag.h_raw;
    s.accel_mps2 = to_vec(tr.mpu.accel_raw) / a_lsb * bbx::parse::standard_gravity_mps2;
    s.gyro_rads = to_vec(tr.mpu.gyro_raw) / g_lsb * bbx::parse::rad_per_deg;
    s.mag_uT = to_vec(tr.mag.h_raw).cwiseProduct(asa_factor) * m_res;
    if (at_limit(tr.mpu.accel_raw)) s.flags |= bbx::parse::flag_accel_saturated;
    if (at_limit(tr.mpu.gyro_raw)) s.flags |= bbx::parse::flag_gyro_saturated;
    if (tr.mag.hofl) s.flags |= bbx::parse::flag_mag_overflow;
    if (!tr.mag.drdy) s.flags |= bbx::parse::flag_mag_not_ready;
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
