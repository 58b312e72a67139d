// E-compass initialisation: recovers known orientations, refuses non-static or degenerate
// windows, and removes the MARG filter's slow convergence from the identity (thesis Fig. 4.12).
#include <cmath>

#include <gtest/gtest.h>

#include <bbx/fusion/ecompass.hpp>
#include <bbx/fusion/fuse.hpp>

#include "static_data.hpp"

namespace {

using bbx::fusion::EulerZyxDeg;

class EcompassTruth : public ::testing::TestWithParam<EulerZyxDeg> {};

TEST_P(EcompassTruth, RecoversNoiseFreeOrientation) {
  const Eigen::Quaterniond truth = bbx::fusion::quaternion_from_euler_zyx_deg(GetParam());
  const Eigen::Matrix3d f_from_nwu = truth.toRotationMatrix().transpose();
  const Eigen::Vector3d accel = f_from_nwu * Eigen::Vector3d(0, 0, 9.81);
  const Eigen::Vector3d mag = f_from_nwu * bbx::fusion::test::field_in_nwu_uT;
  const Eigen::Quaterniond q = bbx::fusion::ecompass_nwu_from_f(accel, mag);
  EXPECT_NEAR(q.angularDistance(truth), 0.0, 1e-12);
  EXPECT_GE(q.w(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Orientations, EcompassTruth,
                         ::testing::Values(EulerZyxDeg{0, 0, 0}, EulerZyxDeg{0, 0, 90},
                                           EulerZyxDeg{20, -10, 40}, EulerZyxDeg{-35, 40, 120},
                                           EulerZyxDeg{170, 5, -100}, EulerZyxDeg{0, 0, 180}));

TEST(Ecompass, RejectsMotionAndDegenerateField) {
  const auto samples = bbx::fusion::test::static_samples(Eigen::Quaterniond::Identity(), 1.0, 100.0, 3);
  std::vector<Eigen::Vector3d> a, g, m;
  for (const auto& s : samples) {
    a.push_back(s.accel_mps2);
    g.push_back(s.gyro_rads);
    m.push_back(s.mag_uT);
  }
  const bbx::fusion::EcompassParams params;
  EXPECT_NO_THROW((void)bbx::fusion::ecompass_init(a, g, m, params));
  auto g_moving = g;
  g_moving[50] = Eigen::Vector3d(0.0, 0.0, 0.5);
  EXPECT_THROW((void)bbx::fusion::ecompass_init(a, g_moving, m, params), std::runtime_error);
  auto a_shaking = a;
  for (std::size_t k = 0; k < a_shaking.size(); k += 2) a_shaking[k] *= 1.2;
  EXPECT_THROW((void)bbx::fusion::ecompass_init(a_shaking, g, m, params), std::runtime_error);
  std::vector<Eigen::Vector3d> m_parallel(a.size(), Eigen::Vector3d(0.1, 0.0, 30.0));
  EXPECT_THROW((void)bbx::fusion::ecompass_init(a, g, m_parallel, params), std::runtime_error);
  EXPECT_THROW((void)bbx::fusion::ecompass_nwu_from_f(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, 5)),
               std::invalid_argument);
}

// Device at rest, yawed 90 deg from nwu: from the identity the MARG filter needs seconds
// (beta = 0.1 rad/s turns at most ~5.7 deg/s); initialised by e-compass it is right at once
// (within the ~1 deg the 0.3 uT magnetometer noise moves a beta = 0.1 filter).
TEST(Ecompass, MargStartsConverged) {
  const Eigen::Quaterniond truth = bbx::fusion::quaternion_from_euler_zyx_deg({5, -3, 90});
  const auto samples = bbx::fusion::test::static_samples(truth, 20.0, 100.0, 11);
  bbx::fusion::FuseParams p;
  p.alignment = bbx::fusion::Alignment::none();
  p.mode = bbx::fusion::FusionMode::marg;
  p.init = bbx::fusion::InitMode::identity;
  const auto from_identity = bbx::fusion::fuse(samples, p);
  p.init = bbx::fusion::InitMode::ecompass;
  const auto from_ecompass = bbx::fusion::fuse(samples, p);
  ASSERT_TRUE(from_ecompass.ecompass.has_value());
  EXPECT_EQ(from_ecompass.ecompass->samples_used, 100u);
  constexpr double deg = 180.0 / 3.14159265358979323846;
  for (std::size_t k = 0; k < samples.size(); ++k)
    EXPECT_LT(from_ecompass.samples[k].nwu_from_f.angularDistance(truth) * deg, 1.5) << "sample " << k;
  EXPECT_GT(from_identity.samples[100].nwu_from_f.angularDistance(truth) * deg, 45.0);
  // After 20 s both agree with the truth.
  EXPECT_LT(from_identity.samples.back().nwu_from_f.angularDistance(truth) * deg, 0.5);
}

}  // namespace
