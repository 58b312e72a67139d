#include <cstdio>
#include <gtest/gtest.h>
#include "sim_drive.hpp"
TEST(Debug, Series) {
  const char* name = std::getenv("NAV_DEBUG");
  if (!name) GTEST_SKIP();
  auto d = navtest::simulate_drive(name);
  if (std::getenv("NAV_GYROSM")) for (auto& x : d.calibrated) x.gyro_rads = d.sim.errors.gyro.scale_misalignment.inverse() * x.gyro_rads;
  bbx::nav::NavInput in{d.calibrated, d.gps, d.scenario.body_from_mpu, d.scenario.earth.gravity_mps2};
  auto prm = navtest::sim_params();
  if (std::getenv("NAV_NOMAG")) prm.use_magnetometer = false;
  if (std::getenv("NAV_NONHC")) prm.nhc_min_speed_mps = 49;
  if (std::getenv("NAV_LAT")) prm.gps_latency_s = std::atof(std::getenv("NAV_LAT"));
  if (std::getenv("NAV_DECL")) prm.declination_deg = std::atof(std::getenv("NAV_DECL"));
  if (std::getenv("NAV_ACC")) prm.accel_noise_mps2_rthz = std::atof(std::getenv("NAV_ACC"));
  const auto r = bbx::nav::navigate(in, prm);
  std::printf("%s\n%s\n", navtest::describe("smoothed", navtest::compare(d, r.smoothed)).c_str(), navtest::describe("forward", navtest::compare(d, r.forward)).c_str());
  if (std::getenv("NAV_QUIET")) return;
  if (std::getenv("NAV_VB")) {
    for (std::size_t i = 0; i < r.smoothed.size(); i += 100) {
      const auto& t = d.sim.truth[i];
      const Eigen::Vector3d vb = t.ned_from_body.conjugate() * t.velocity_ned_mps;
      const Eigen::Vector3d fb = d.scenario.body_from_mpu * d.calibrated[i].accel_mps2;
      const Eigen::Vector3d ftrue = t.ned_from_body.conjugate() * (t.accel_ned_mps2 - Eigen::Vector3d(0,0,d.scenario.earth.gravity_mps2));
      std::printf("%6.2f vb %+.4f %+.4f %+.4f  f %+.3f %+.3f %+.3f ftrue %+.3f %+.3f %+.3f\n", t.t_s, vb.x(), vb.y(), vb.z(), fb.x(), fb.y(), fb.z(), ftrue.x(), ftrue.y(), ftrue.z());
    }
    return;
  }
  for (std::size_t i = 0; i < r.smoothed.size(); i += 200) {
    const auto& t = d.sim.truth[i]; const auto& s = r.smoothed[i]; const auto& f = r.forward[i];
    const Eigen::Vector3d bt = d.scenario.body_from_mpu * (d.sim.accel_offset_mps2[i] - d.sim.errors.accel.offset_mps2);
    std::printf("%6.1f spd %6.2f | roll s %+.3f f %+.3f (sig %.3f) pitch s %+.3f f %+.3f hdg s %+.3f f %+.3f | ba %+.3f %+.3f %+.3f true %+.4f %+.4f | bg %+.5f %+.5f %+.5f\n",
      t.t_s, t.speed_mps*3.6, s.roll_deg - t.roll_deg, f.roll_deg - t.roll_deg, s.roll_sigma_deg, s.pitch_deg - t.pitch_deg, f.pitch_deg - t.pitch_deg,
      std::remainder(s.heading_deg - t.heading_deg, 360.0), std::remainder(f.heading_deg - t.heading_deg, 360.0),
      s.accel_bias_body_mps2.x(), s.accel_bias_body_mps2.y(), s.accel_bias_body_mps2.z(), bt.x(), bt.y(),
      s.gyro_bias_body_rads.x(), s.gyro_bias_body_rads.y(), s.gyro_bias_body_rads.z());
  }
}
