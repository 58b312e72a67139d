// Six-point accelerometer calibration, thesis 2.12, thesis 2.13, on constructed readings.
#include <gtest/gtest.h>

#include <bbx/calib/accel_fit.hpp>
#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>

namespace bbx::calib {
namespace {

// Readings in counts built from a known offset and half range per axis (the thesis's six-point
// offsets, thesis 4.2, and 1 g = 16384 counts at +-2 g), cross-axis components arbitrary.
SixPointReadings thesis_like_counts() {
  const Eigen::Vector3d off(179.26, 321.78, 2148.34);
  const Eigen::Vector3d half(16384.0, 16300.0, 16500.0);
  SixPointReadings r;
  r.x_up = Eigen::Vector3d(off.x() + half.x(), 12.0, -40.0);
  r.x_down = Eigen::Vector3d(off.x() - half.x(), 30.0, 55.0);
  r.y_up = Eigen::Vector3d(-7.0, off.y() + half.y(), 21.0);
  r.y_down = Eigen::Vector3d(3.0, off.y() - half.y(), -9.0);
  r.z_up = Eigen::Vector3d(100.0, -100.0, off.z() + half.z());
  r.z_down = Eigen::Vector3d(-50.0, 60.0, off.z() - half.z());
  return r;
}

TEST(SixPoint, TermsAreEquations212And213) {
  const SixPointTerms t = six_point_terms(thesis_like_counts());
  // thesis 2.12: (L1x + L2x)/2 etc.; thesis 2.13: (L1x - L2x)/2 = 1/m.
  EXPECT_DOUBLE_EQ(t.offset.x(), ((179.26 + 16384.0) + (179.26 - 16384.0)) / 2.0);
  EXPECT_DOUBLE_EQ(t.offset.y(), ((321.78 + 16300.0) + (321.78 - 16300.0)) / 2.0);
  EXPECT_DOUBLE_EQ(t.offset.z(), ((2148.34 + 16500.0) + (2148.34 - 16500.0)) / 2.0);
  EXPECT_DOUBLE_EQ(t.half_range.x(), 16384.0);
  EXPECT_DOUBLE_EQ(t.half_range.y(), 16300.0);
  EXPECT_DOUBLE_EQ(t.half_range.z(), 16500.0);
}

TEST(SixPoint, MatchesAppendixAScriptOnItsSampleOrder) {
  // Appendix A's calib_accel_6_points uses axplus(1), axminus(1), ... with
  // accel_scale = 1/((plus - minus)/2): for +-16384 counts that is 1/16384 = 0.000061 (thesis 4.2).
  SixPointReadings r;
  r.x_up.x() = 16384.0 + 179.26;
  r.x_down.x() = -16384.0 + 179.26;
  r.y_up.y() = 16384.0 + 321.78;
  r.y_down.y() = -16384.0 + 321.78;
  r.z_up.z() = 16384.0 + 2148.34;
  r.z_down.z() = -16384.0 + 2148.34;
  const SixPointTerms t = six_point_terms(r);
  EXPECT_NEAR(1.0 / t.half_range.x(), 0.000061, 5e-7);
  EXPECT_NEAR(t.offset.x(), 179.26, 1e-9);
  EXPECT_NEAR(t.offset.y(), 321.78, 1e-9);
  EXPECT_NEAR(t.offset.z(), 2148.34, 1e-9);
}

TEST(SixPoint, SiCalibrationMapsEachPoseToOneG) {
  SixPointReadings counts = thesis_like_counts();
  const double k = imu::standard_gravity_mps2 / 16384.0;  // +-2 g
  SixPointReadings si{counts.x_up * k, counts.x_down * k, counts.y_up * k,
                      counts.y_down * k, counts.z_up * k, counts.z_down * k};
  const AccelFitResult r = fit_accel_six_point(si);
  EXPECT_NEAR(r.offset_mps2.x(), 179.26 * k, 1e-12);
  EXPECT_NEAR(r.offset_mps2.z(), 2148.34 * k, 1e-12);
  EXPECT_NEAR(r.matrix(0, 0), 16384.0 / 16384.0, 1e-12);
  EXPECT_NEAR(r.matrix(1, 1), 16384.0 / 16300.0, 1e-12);
  EXPECT_NEAR(r.matrix(2, 2), 16384.0 / 16500.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.matrix(0, 1), 0.0);
  // The vertical component of each pose is exactly +-1 g after correction.
  const Eigen::Vector3d up = r.matrix * (si.y_up - r.offset_mps2);
  EXPECT_NEAR(up.y(), imu::standard_gravity_mps2, 1e-9);
  EXPECT_TRUE(r.report.passed());
  EXPECT_GT(r.report.quality.at("norm_error_rms_before_mg"), 50.0);  // z: +138 mg and -124 mg
}

TEST(SixPoint, VerticalOnlyReadingsSkipTheTiltGate) {
  const double k = imu::standard_gravity_mps2 / 16384.0;
  SixPointReadings r;  // as the #[f f]# record stores them: one axis per pose
  r.cross_axes_known = false;
  r.x_up.x() = 16563.0 * k;
  r.x_down.x() = -16205.0 * k;
  r.y_up.y() = 16706.0 * k;
  r.y_down.y() = -16062.0 * k;
  r.z_up.z() = 18532.0 * k;
  r.z_down.z() = -14236.0 * k;
  const AccelFitResult f = fit_accel_six_point(r);
  EXPECT_TRUE(f.report.passed());
  EXPECT_NEAR(f.offset_mps2.z(), 2148.0 * k, 1e-12);
  EXPECT_NEAR(f.report.quality.at("norm_error_rms_after_mg"), 0.0, 1e-9);
  EXPECT_EQ(f.report.quality.count("pose_tilt_max_deg"), 0u);
  for (const auto& g : f.report.gates) EXPECT_NE(g.name, "accel.six_point.tilt");
}

TEST(SixPoint, SwappedPositionsFailTheOrderGate) {
  SixPointReadings r = thesis_like_counts();
  std::swap(r.z_up, r.z_down);
  const AccelFitResult f = fit_accel_six_point(r);
  EXPECT_FALSE(f.report.passed());
  const auto failed = failed_gates(f.report.gates);
  ASSERT_FALSE(failed.empty());
  EXPECT_EQ(failed.front().name, "accel.six_point.order");
}

TEST(SixPoint, PicksPosesFromStaticMeans) {
  const double g = imu::standard_gravity_mps2;
  std::vector<Eigen::Vector3d> poses{
      {0.1, 0.2, g},  {0.0, g, 0.3},  {-g, 0.1, 0.0}, {0.2, 0.1, -g},
      {g, 0.0, 0.1},  {0.3, -g, 0.1}, {0.5 * g, 0.5 * g, 0.7 * g}};
  const auto six = six_point_from_poses(poses);
  ASSERT_TRUE(six.has_value());
  EXPECT_EQ(six->x_up, poses[4]);
  EXPECT_EQ(six->x_down, poses[2]);
  EXPECT_EQ(six->y_up, poses[1]);
  EXPECT_EQ(six->y_down, poses[5]);
  EXPECT_EQ(six->z_up, poses[0]);
  EXPECT_EQ(six->z_down, poses[3]);
  poses.erase(poses.begin() + 3);  // no z-down pose
  EXPECT_FALSE(six_point_from_poses(poses).has_value());
}

}  // namespace
}  // namespace bbx::calib
