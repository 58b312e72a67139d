// Truth consistency (acceptance 1): the attitude integrated from the truth angular velocity
// reproduces the truth quaternion; velocity/acceleration are the derivatives of position/velocity;
// specific force is R^T (a - g); body rate matches the attitude's finite difference.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include <bbx/sim/scenario_builders.hpp>
#include <bbx/sim/trajectory.hpp>

#include "test_support.hpp"

namespace bbx::sim {
namespace {

using test::kDeg;

/// 120 s of every rotational segment type.
Scenario rotation_mix() {
  Scenario s;
  s.name = "rotation_mix";
  RandomRotationSegment r1;
  r1.duration_s = 30.0;
  r1.seed = 5;
  s.segments.emplace_back(r1);
  RotationSegment rot;
  rot.duration_s = 10.0;
  rot.axis_body = Eigen::Vector3d(1.0, 1.0, 0.3);
  rot.rate_dps = 90.0;
  s.segments.emplace_back(rot);
  TumbleSegment tum;
  tum.duration_s = 40.0;
  tum.spin_rate_dps = 120.0;
  tum.tilt_cycles = 2.0;
  s.segments.emplace_back(tum);
  PoseSegment p;
  p.duration_s = 10.0;
  p.transition_s = 5.0;
  p.heading_deg = 135.0;
  p.pitch_deg = 20.0;
  p.roll_deg = -30.0;
  s.segments.emplace_back(p);
  RandomRotationSegment r2;
  r2.duration_s = 30.0;
  r2.seed = 6;
  r2.rms_rate_dps = 250.0;
  s.segments.emplace_back(r2);
  return s;
}

Eigen::Quaterniond qdot(const Eigen::Quaterniond& q, const Eigen::Vector3d& w) {
  const Eigen::Quaterniond wq(0.0, w.x(), w.y(), w.z());
  Eigen::Quaterniond d = q * wq;  // dq/dt = 1/2 q (x) [0, w_body]
  d.coeffs() *= 0.5;
  return d;
}

/// RK4 on dq/dt = q w / 2 at 1 kHz using only truth angular velocity; returns the max error, deg.
double integrate_and_compare(const Scenario& s) {
  const Trajectory traj(s);
  const double h = 1e-3;
  Eigen::Quaterniond q = traj.at(0.0).ned_from_mpu;
  double max_err = 0.0;
  const auto n = static_cast<int>(std::floor(traj.duration_s() / h));
  for (int k = 0; k < n; ++k) {
    const double t = k * h;
    const Eigen::Vector3d w1 = traj.at(t).gyro_in_mpu_rads;
    const Eigen::Vector3d w2 = traj.at(t + 0.5 * h).gyro_in_mpu_rads;
    const Eigen::Vector3d w3 = traj.at(t + h).gyro_in_mpu_rads;
    auto add = [](const Eigen::Quaterniond& a, const Eigen::Quaterniond& b, double f) {
      Eigen::Quaterniond r;
      r.coeffs() = a.coeffs() + f * b.coeffs();
      return r;
    };
    const Eigen::Quaterniond k1 = qdot(q, w1);
    const Eigen::Quaterniond k2 = qdot(add(q, k1, 0.5 * h), w2);
    const Eigen::Quaterniond k3 = qdot(add(q, k2, 0.5 * h), w2);
    const Eigen::Quaterniond k4 = qdot(add(q, k3, h), w3);
    q.coeffs() += h / 6.0 * (k1.coeffs() + 2.0 * k2.coeffs() + 2.0 * k3.coeffs() + k4.coeffs());
    q.normalize();
    if ((k + 1) % 100 == 0) {
      max_err = std::max(max_err, test::angle_deg(q, traj.at(t + h).ned_from_mpu));
    }
  }
  return max_err;
}

TEST(Truth, IntegratedAngularVelocityReproducesAttitude120s) {
  const Scenario s = rotation_mix();
  ASSERT_NEAR(s.duration_s(), 120.0, 1e-12);
  const double err = integrate_and_compare(s);
  std::printf("[ truth ] rotation mix 120 s: max attitude error of integrated gyro truth %.3g deg\n", err);
  EXPECT_LT(err, 0.01);
}

TEST(Truth, IntegratedAngularVelocityReproducesAttitudeInCrashes) {
  for (const char* name : {"rollover", "side_impact", "city_drive_frontal_crash", "simulation_2"}) {
    const double err = integrate_and_compare(test::bundled(name));
    std::printf("[ truth ] %s: max attitude error %.3g deg\n", name, err);
    EXPECT_LT(err, 0.01) << name;
  }
}

/// Central differences with a small step at many times (offset grid avoids segment boundaries).
void check_derivatives(const Scenario& s) {
  const Trajectory traj(s);
  const Eigen::Vector3d g_ned(0.0, 0.0, s.earth.gravity_mps2);
  const double h = 1e-5;
  double max_v = 0.0, max_a = 0.0, max_f = 0.0, max_w = 0.0;
  for (double t = 0.0123; t < traj.duration_s() - 0.01; t += 0.0371) {
    const TruthState m = traj.at(t - h), c = traj.at(t), p = traj.at(t + h);
    const Eigen::Vector3d v_fd = (p.position_ned_m - m.position_ned_m) / (2.0 * h);
    const Eigen::Vector3d a_fd = (p.velocity_ned_mps - m.velocity_ned_mps) / (2.0 * h);
    const Eigen::Matrix3d r = c.ned_from_mpu.toRotationMatrix();
    const Eigen::Vector3d f = r.transpose() * (a_fd - g_ned);
    const Eigen::AngleAxisd d(m.ned_from_mpu.conjugate() * p.ned_from_mpu);
    const Eigen::Vector3d w_fd = d.angle() * d.axis() / (2.0 * h);
    const double scale = 1.0 + c.accel_ned_mps2.norm() / 10.0;
    max_v = std::max(max_v, (v_fd - c.velocity_ned_mps).norm());
    max_a = std::max(max_a, (a_fd - c.accel_ned_mps2).norm() / scale);
    max_f = std::max(max_f, (f - c.accel_in_mpu_mps2).norm() / scale);
    max_w = std::max(max_w, (w_fd - c.gyro_in_mpu_rads).norm());
  }
  std::printf("[ truth ] %s: max |dp/dt - v| %.2g m/s, |dv/dt - a| %.2g m/s^2, "
              "|R^T(a - g) - f| %.2g m/s^2, |w_fd - w| %.2g rad/s\n",
              s.name.c_str(), max_v, max_a, max_f, max_w);
  EXPECT_LT(max_v, 1e-4);
  EXPECT_LT(max_a, 2e-3);
  EXPECT_LT(max_f, 2e-3);
  EXPECT_LT(max_w, 1e-4);
}

TEST(Truth, SpecificForceIsRTransposeOfAMinusG) {
  for (const char* name : {"city_drive_frontal_crash", "side_impact", "rollover", "factory_calibration"}) {
    check_derivatives(test::bundled(name));
  }
  check_derivatives(rotation_mix());
  check_derivatives(car_like(120.0));
}

TEST(Truth, MagneticFieldIsEarthFieldInTheAk8963Frame) {
  const Scenario s = test::bundled("simulation_2");
  const Trajectory traj(s);
  const double inc = s.earth.inclination_deg * kDeg, dec = s.earth.declination_deg * kDeg;
  const Eigen::Vector3d m_ned = s.earth.field_total_uT *
      Eigen::Vector3d(std::cos(inc) * std::cos(dec), std::cos(inc) * std::sin(dec), std::sin(inc));
  for (double t = 0.3; t < 90.0; t += 1.7) {
    const TruthState c = traj.at(t);
    const Eigen::Vector3d m_mpu = c.ned_from_mpu.conjugate() * m_ned;
    // x_mag = y_mpu, y_mag = x_mpu, z_mag = -z_mpu (conventions.md).
    EXPECT_NEAR(c.mag_in_mag_uT.x(), m_mpu.y(), 1e-9);
    EXPECT_NEAR(c.mag_in_mag_uT.y(), m_mpu.x(), 1e-9);
    EXPECT_NEAR(c.mag_in_mag_uT.z(), -m_mpu.z(), 1e-9);
  }
}

}  // namespace
}  // namespace bbx::sim
