#pragma once
// Accelerometer calibration (thesis 2.2.2): six-point (thesis 2.12, thesis 2.13) and nonlinear
// least squares on static poses (thesis 2.14, thesis 2.15, thesis 2.16, thesis 2.17,
// Levenberg-Marquardt with Ceres), with an extended model
// that adds three non-orthogonality terms (as in imu_tk). Correction model (all SI):
//   corrected_mps2 = matrix * (raw_mps2 - offset_mps2)
// where matrix is diag(scale) for the axis-aligned model and upper triangular for the
// misalignment model (the upper-triangular form fixes the rotation gauge that |a| alone cannot
// observe: corrected z follows the sensor z axis, corrected y lies in the sensor y-z plane).
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <bbx/calib/fit_report.hpp>
#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>

namespace bbx::calib {

/// The six readings L1..L6 of thesis 2.12, thesis 2.13, in any one unit (counts or m/s^2).
struct SixPointReadings {
  Eigen::Vector3d x_up = Eigen::Vector3d::Zero();    ///< L1
  Eigen::Vector3d x_down = Eigen::Vector3d::Zero();  ///< L2
  Eigen::Vector3d y_up = Eigen::Vector3d::Zero();    ///< L3
  Eigen::Vector3d y_down = Eigen::Vector3d::Zero();  ///< L4
  Eigen::Vector3d z_up = Eigen::Vector3d::Zero();    ///< L5
  Eigen::Vector3d z_down = Eigen::Vector3d::Zero();  ///< L6
  /// False when only the vertical axis of each pose is known (the `#[f f]#` record stores
  /// e.g. only ax with X up): the other components are then ignored and the tilt check skipped.
  bool cross_axes_known = true;
};

/// thesis 2.12: offset_k = (up_k + down_k)/2;
/// thesis 2.13: 1/m_k = half_range_k = (up_k - down_k)/2,
/// in the unit of the readings (half_range is "one g" in that unit).
struct SixPointTerms {
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_range = Eigen::Vector3d::Zero();
};
[[nodiscard]] SixPointTerms six_point_terms(const SixPointReadings& readings);

struct AccelFitParams {
  /// Magnitude the corrected static readings are fitted to. Standard gravity by default (the
  /// thesis fits |a| = 1 g); pass local gravity to calibrate against the local field.
  double gravity_mps2 = imu::standard_gravity_mps2;
  /// Model for fit_accel_lsq: "axis" (6 parameters, thesis 2.16), "misalignment" (9), or "auto"
  /// (misalignment when at least auto_misalignment_min_poses distinct poses exist).
  std::string model = "auto";
  std::size_t min_poses_axis = 6;
  std::size_t min_poses_misalignment = 9;
  std::size_t auto_misalignment_min_poses = 12;
  /// Two pose directions closer than this count as one pose.
  double distinct_pose_min_angle_deg = 15.0;
  // Plausibility bounds (MPU-9250 product specification, Table 2: sensitivity tolerance +-3 %,
  // zero-g offset +-60/+-80 mg, cross-axis sensitivity +-2 %), with margin.
  double max_offset_mg = 300.0;
  double max_scale_error = 0.10;         ///< |scale - 1| bound
  double max_cross_axis = 0.05;          ///< |off-diagonal| bound of the matrix
  double max_condition_number = 1.0e8;   ///< of J^T J at the solution (normalised parameters)
  double max_norm_error_rms_mg = 20.0;   ///< residual |a|-g after correction
  [[nodiscard]] std::vector<std::string> validate() const;
};

struct AccelFitResult {
  Eigen::Vector3d offset_mps2 = Eigen::Vector3d::Zero();
  Eigen::Matrix3d matrix = Eigen::Matrix3d::Identity();
  FitReport report;
};

/// Six-point calibration from readings in m/s^2 (datasheet scale), thesis 2.12, thesis 2.13:
/// offset = thesis 2.12, matrix = diag(gravity / half_range).
[[nodiscard]] AccelFitResult fit_accel_six_point(const SixPointReadings& readings_mps2,
                                                 const AccelFitParams& params = {});

/// Picks the six axis-up/axis-down poses out of static pose means (each axis within 25 deg of
/// vertical); nullopt if one of the six is missing.
[[nodiscard]] std::optional<SixPointReadings> six_point_from_poses(
    std::span<const Eigen::Vector3d> pose_means_mps2);

/// Number of distinct pose directions (greedy clustering at distinct_pose_min_angle_deg).
[[nodiscard]] std::size_t count_distinct_poses(std::span<const Eigen::Vector3d> poses_mps2,
                                               double min_angle_deg);

/// Nonlinear least squares over static readings (pose means or samples), thesis 2.14, thesis 2.15,
/// thesis 2.16, thesis 2.17.
/// Started from the axis-aligned linear quadric fit (not the source's [0 0 0 1 1 1]).
[[nodiscard]] AccelFitResult fit_accel_lsq(std::span<const Eigen::Vector3d> static_mps2,
                                           const AccelFitParams& params = {});

/// |a| - g statistics in mg for raw and corrected readings (for reports and `check`).
struct NormError {
  double rms_mg = 0.0;
  double max_abs_mg = 0.0;
};
[[nodiscard]] NormError accel_norm_error(std::span<const Eigen::Vector3d> accel_mps2,
                                         const Eigen::Vector3d& offset_mps2,
                                         const Eigen::Matrix3d& matrix, double gravity_mps2);

}  // namespace bbx::calib
