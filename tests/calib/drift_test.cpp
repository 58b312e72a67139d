// Drift check: power-on averages (#[l l]#) against factory averages (#[f f]#).
#include <gtest/gtest.h>

#include <bbx/calib/drift_check.hpp>

namespace bbx::calib {
namespace {

TEST(Drift, SameDeviceAtDifferentScalesHasNoDrift) {
  // Factory at +-2 g / 250 dps, power-on at +-8 g / 2000 dps: same physical values.
  StaticAverages f{{179.0, 314.0, 18568.0}, {131.0, -65.5, 262.0}, 0, 0};
  StaticAverages o{{179.0 / 4.0, 314.0 / 4.0, 18568.0 / 4.0}, {16.4, -8.2, 32.8}, 2, 3};
  const DriftResult r = check_drift(f, o);
  EXPECT_FALSE(r.recalibration_needed);
  EXPECT_NEAR(r.gyro_change_dps.norm(), 0.0, 1e-12);
  EXPECT_NEAR(r.accel_norm_change_mg, 0.0, 1e-9);
}

TEST(Drift, GyroBiasShiftBeyondTheLimitIsFlagged) {
  StaticAverages f{{0.0, 0.0, 16384.0}, {131.0, 0.0, 0.0}, 0, 0};
  StaticAverages o = f;
  o.gyro_raw.x() += 2.5 * 131.0;  // +2.5 dps > 2 dps
  const DriftResult r = check_drift(f, o);
  EXPECT_TRUE(r.recalibration_needed);
  EXPECT_FALSE(r.gyro_ok);
  EXPECT_NEAR(r.gyro_change_dps.x(), 2.5, 1e-12);
  ASSERT_FALSE(r.reasons.empty());
  EXPECT_NE(r.reasons.front().find("gx"), std::string::npos);
  o.gyro_raw.x() = 131.0 + 1.9 * 131.0;
  EXPECT_FALSE(check_drift(f, o).recalibration_needed);
}

TEST(Drift, AccelNormShiftIsFlaggedPoseChangeIsOnlyReported) {
  StaticAverages f{{0.0, 0.0, 16384.0}, {0.0, 0.0, 0.0}, 0, 0};
  StaticAverages o = f;
  o.accel_raw.z() = 16384.0 * 1.06;  // |a| up 60 mg > 50 mg
  EXPECT_TRUE(check_drift(f, o).recalibration_needed);
  o.accel_raw = Eigen::Vector3d(16384.0 * std::sin(0.3), 0.0, 16384.0 * std::cos(0.3));  // tilted
  const DriftResult r = check_drift(f, o);
  EXPECT_FALSE(r.recalibration_needed);
  EXPECT_NEAR(r.pose_angle_deg, 0.3 * 180.0 / 3.14159265358979323846, 1e-9);
  EXPECT_FALSE(r.reasons.empty());
}

}  // namespace
}  // namespace bbx::calib
