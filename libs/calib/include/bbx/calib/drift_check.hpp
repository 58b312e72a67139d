#pragma once
// Drift check (thesis 3.2.1): the power-on averages (`#[l l]#`) compared with the factory
// averages (`#[f f]#`); a gyro bias or accelerometer reading that moved beyond the thresholds
// means "recalibration needed", as the source intends.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace bbx::calib {

/// Averages of a static capture in counts, with the scale codes they were taken at.
struct StaticAverages {
  Eigen::Vector3d accel_raw = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_raw = Eigen::Vector3d::Zero();
  int accel_fs_code = 0;
  int gyro_fs_code = 0;
};

struct DriftParams {
  /// Largest accepted change of the gyro bias per axis. The MPU-9250's initial zero-rate
  /// tolerance is +-5 dps (product specification, Table 1); a change of 2 dps integrates to
  /// 120 deg per minute of heading error, far beyond what fusion can absorb unnoticed.
  double max_gyro_change_dps = 2.0;
  /// Largest accepted change of |a| (pose-independent; both captures are static). The zero-g
  /// initial tolerance is +-60 mg (x, y) / +-80 mg (z) (Table 2).
  double max_accel_norm_change_mg = 50.0;
  /// Above this angle between the two mean accel directions the per-axis accel difference is
  /// reported as pose-dependent (informational only).
  double pose_change_deg = 10.0;
};

struct DriftResult {
  Eigen::Vector3d gyro_change_dps = Eigen::Vector3d::Zero();   ///< power-on minus factory
  Eigen::Vector3d accel_change_mg = Eigen::Vector3d::Zero();   ///< per axis (pose-dependent)
  double accel_norm_change_mg = 0.0;
  double pose_angle_deg = 0.0;    ///< angle between the mean accel vectors
  bool gyro_ok = true;
  bool accel_ok = true;
  bool recalibration_needed = false;
  std::vector<std::string> reasons;
};

/// Throws std::invalid_argument on bad scale codes.
[[nodiscard]] DriftResult check_drift(const StaticAverages& factory, const StaticAverages& power_on,
                                      const DriftParams& params = {});

}  // namespace bbx::calib
