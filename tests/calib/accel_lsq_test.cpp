// Accelerometer least squares (thesis 2.14, thesis 2.15, thesis 2.16, thesis 2.17, Ceres LM) on
// constructed static poses.
#include <gtest/gtest.h>

#include <bbx/calib/accel_fit.hpp>
#include "cost_functions.hpp"

#include "constructed.hpp"

namespace bbx::calib {
namespace {

constexpr double g0 = imu::standard_gravity_mps2;

// Raw readings of a sensor with correction (offset, matrix): raw = matrix^-1 (g u) + offset.
std::vector<Eigen::Vector3d> poses(int n, const Eigen::Vector3d& offset, const Eigen::Matrix3d& M) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& u : test::fibonacci_sphere(n)) out.push_back(M.inverse() * (g0 * u) + offset);
  return out;
}

TEST(AccelCost, AxisNormCostIsEquation216) {
  // e = sum(((a - d)/(1/m))^2) - 1 in the thesis's units: counts, m = 1/16384 per count.
  const Eigen::Vector3d a(100.0, -200.0, 16000.0);
  const double off[3] = {10.0, 20.0, -30.0};
  const double scale[3] = {g0 / 16384.0, g0 / 16300.0, g0 / 16500.0};  // SI form: m_k * g
  double r = 0.0;
  cost::AccelAxisNormCost c(a, g0);
  ASSERT_TRUE(c(off, scale, &r));
  const double expect = std::pow((100.0 - 10.0) / 16384.0, 2) + std::pow((-200.0 - 20.0) / 16300.0, 2) +
                        std::pow((16000.0 + 30.0) / 16500.0, 2) - 1.0;
  EXPECT_NEAR(r, expect, 1e-15);
}

TEST(AccelLsq, AxisModelRecoversConstructedParametersExactly) {
  const Eigen::Vector3d off(0.107, 0.188, 1.307);  // thesis 4.3 in m/s^2 (approx.)
  const Eigen::Matrix3d M = Eigen::Vector3d(1.004, 0.997, 1.006).asDiagonal();
  const auto a = poses(14, off, M);
  AccelFitParams p;
  p.model = "axis";
  const AccelFitResult r = fit_accel_lsq(a, p);
  EXPECT_TRUE(r.report.passed());
  EXPECT_EQ(r.report.model, "axis");
  EXPECT_LT((r.offset_mps2 - off).norm(), 1e-9);
  EXPECT_LT((r.matrix - M).norm(), 1e-9);
  EXPECT_LT(r.report.quality.at("norm_error_rms_after_mg"), 1e-6);
  EXPECT_GT(r.report.quality.at("norm_error_rms_before_mg"), 50.0);
}

TEST(AccelLsq, MisalignmentModelRecoversUpperTriangularMatrix) {
  const Eigen::Vector3d off(-0.05, 0.12, 0.3);
  Eigen::Matrix3d M;
  M << 1.004, 0.003, -0.002, 0.0, 0.997, 0.004, 0.0, 0.0, 1.006;
  const auto a = poses(24, off, M);
  const AccelFitResult r = fit_accel_lsq(a);  // auto: 24 distinct poses -> misalignment
  EXPECT_EQ(r.report.model, "misalignment");
  EXPECT_TRUE(r.report.passed());
  EXPECT_LT((r.offset_mps2 - off).norm(), 1e-9);
  EXPECT_LT((r.matrix - M).norm(), 1e-9);
}

TEST(AccelLsq, TooFewPosesAreRefusedByThePoseGate) {
  const auto a = poses(4, Eigen::Vector3d(0.1, 0.1, 0.1), Eigen::Matrix3d::Identity());
  const AccelFitResult r = fit_accel_lsq(a);
  EXPECT_FALSE(r.report.passed());
  EXPECT_EQ(failed_gates(r.report.gates).front().name, "accel.poses");
}

TEST(AccelLsq, SingleOrientationIsRefused) {
  // The thesis's 1000 samples "on a table" are one pose: offsets and scales are not observable.
  std::vector<Eigen::Vector3d> a(1000, Eigen::Vector3d(0.1, 0.2, g0 + 1.3));
  for (std::size_t i = 0; i < a.size(); ++i) a[i].x() += 1e-4 * static_cast<double>(i % 7);
  const AccelFitResult r = fit_accel_lsq(a);
  EXPECT_FALSE(r.report.passed());
  bool named = false;
  for (const auto& gate : failed_gates(r.report.gates)) named = named || gate.name == "accel.poses";
  EXPECT_TRUE(named);
}

}  // namespace
}  // namespace bbx::calib
