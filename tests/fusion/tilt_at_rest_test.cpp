// Acceptance 4: at rest, fused roll/pitch agree with the accelerometer tilt formulas of thesis
// thesis 2.41, thesis 2.42 to 0.1 deg.
// thesis 2.40 models the normalised specific force as [-sin(theta)cos(phi), sin(phi),
// cos(theta)cos(phi)], i.e. nwu_from_f = Rz(psi) Rx(phi) Ry(theta) (a Z-X-Y sequence), while the
// filter's Euler output is Z-Y-X (docs/conventions.md). Both agree for a tilt about one axis;
// for a compound tilt the test compares like with like:
//  - thesis 2.41, thesis 2.42 vs the same Z-X-Y angles taken from the fused quaternion, and
//  - the Z-Y-X output roll_deg/pitch_deg vs the Z-Y-X accelerometer formulas.
// thesis 2.41 as printed divides by sqrt(Gx^2 + Gy^2); thesis 2.40 gives sqrt(Gx^2 + Gz^2) (= cos
// phi),
// which is used here (the printed form returns +-45 deg for any pure roll).
#include <cmath>
#include <iostream>

#include <gtest/gtest.h>

#include <bbx/fusion/fuse.hpp>

#include "static_data.hpp"

namespace {

constexpr double deg = 180.0 / 3.14159265358979323846;

struct TiltCase {
  const char* name;
  double roll_deg, pitch_deg, yaw_deg;
  bool single_axis;
};

class TiltAtRest : public ::testing::TestWithParam<std::tuple<TiltCase, bbx::fusion::FusionMode>> {};

TEST_P(TiltAtRest, MatchesAccelerometerTiltTo0_1Deg) {
  const auto& [c, mode] = GetParam();
  const Eigen::Quaterniond truth =
      bbx::fusion::quaternion_from_euler_zyx_deg({c.roll_deg, c.pitch_deg, c.yaw_deg});
  const auto samples = bbx::fusion::test::static_samples(truth, 30.0, 100.0, 99);
  bbx::fusion::FuseParams p;
  p.mode = mode;
  p.alignment = bbx::fusion::Alignment::none();
  p.init = bbx::fusion::InitMode::identity;  // converge from identity, then judge the last 10 s
  const auto r = bbx::fusion::fuse(samples, p);

  const std::size_t first = samples.size() - 1000;
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  double zyx_roll = 0, zyx_pitch = 0, zxy_roll = 0, zxy_pitch = 0;
  for (std::size_t k = first; k < samples.size(); ++k) {
    g += samples[k].accel_mps2;
    const Eigen::Matrix3d m = r.samples[k].nwu_from_f.toRotationMatrix();
    zyx_roll += r.samples[k].euler.roll_deg;
    zyx_pitch += r.samples[k].euler.pitch_deg;
    zxy_roll += std::asin(m(2, 1)) * deg;             // Rz Rx Ry: R32 = sin(phi)
    zxy_pitch += std::atan2(-m(2, 0), m(2, 2)) * deg; // R31 = -cos(phi)sin(theta), R33 = cos cos
  }
  const double n = 1000.0;
  g /= n;
  zyx_roll /= n, zyx_pitch /= n, zxy_roll /= n, zxy_pitch /= n;

  // thesis 2.41 (corrected denominator) and thesis 2.42.
  const double phi_241 = std::atan(g.y() / std::sqrt(g.x() * g.x() + g.z() * g.z())) * deg;
  const double theta_242 = std::atan(-g.x() / g.z()) * deg;
  // Z-Y-X tilt from the accelerometer.
  const double roll_zyx_acc = std::atan2(g.y(), g.z()) * deg;
  const double pitch_zyx_acc = std::atan(-g.x() / std::sqrt(g.y() * g.y() + g.z() * g.z())) * deg;

  EXPECT_NEAR(zxy_roll, phi_241, 0.1) << c.name;
  EXPECT_NEAR(zxy_pitch, theta_242, 0.1) << c.name;
  EXPECT_NEAR(zyx_roll, roll_zyx_acc, 0.1) << c.name;
  EXPECT_NEAR(zyx_pitch, pitch_zyx_acc, 0.1) << c.name;
  if (c.single_axis) {  // the reported roll_deg/pitch_deg themselves vs thesis 2.41, thesis 2.42
    EXPECT_NEAR(zyx_roll, phi_241, 0.1) << c.name;
    EXPECT_NEAR(zyx_pitch, theta_242, 0.1) << c.name;
  }
  std::cout << c.name << (mode == bbx::fusion::FusionMode::marg ? " MARG" : " IMU")
            << ": thesis 2.41, thesis 2.42 (phi, theta) = (" << phi_241 << ", " << theta_242
            << ") deg, fused Z-X-Y (" << zxy_roll << ", " << zxy_pitch << "), fused Z-Y-X output ("
            << zyx_roll << ", " << zyx_pitch << "), |diff| max = "
            << std::max({std::abs(zxy_roll - phi_241), std::abs(zxy_pitch - theta_242),
                         std::abs(zyx_roll - roll_zyx_acc), std::abs(zyx_pitch - pitch_zyx_acc)})
            << " deg\n";
}

INSTANTIATE_TEST_SUITE_P(
    Orientations, TiltAtRest,
    ::testing::Combine(::testing::Values(TiltCase{"flat", 0, 0, 0, true},
                                         TiltCase{"roll25", 25, 0, 10, true},
                                         TiltCase{"pitch_minus30", 0, -30, -60, true},
                                         TiltCase{"compound", 20, -10, 40, false},
                                         TiltCase{"compound_steep", -35, 40, 120, false}),
                       ::testing::Values(bbx::fusion::FusionMode::imu, bbx::fusion::FusionMode::marg)),
    [](const auto& param_info) {
      return std::string(std::get<0>(param_info.param).name) +
             (std::get<1>(param_info.param) == bbx::fusion::FusionMode::marg ? "_marg" : "_imu");
    });

}  // namespace
