#pragma once
// Data-sufficiency and fit-quality measures for magnetometer calibration (issue 4, "Quality
// gates"): direction coverage on equal-area sphere bins, planarity of the raw point cloud
// (car-like data), radial residual as % of the field, heading coverage for the 2-D fit.
#include <cstddef>
#include <span>

#include <Eigen/Core>

namespace bbx::calib {

/// Fraction of equal-area sphere bins hit by the directions of `vectors` (zero vectors are
/// skipped). Bins: `bands` equal-height bands in z (equal area, Archimedes) times `sectors`
/// equal longitude sectors; 8 x 16 = 128 bins of ~322 deg^2 each by default.
[[nodiscard]] double sphere_coverage(std::span<const Eigen::Vector3d> vectors, int bands = 8,
                                     int sectors = 16);

/// Coverage of the corrected directions soft_iron * (h - hard_iron), without a copy.
[[nodiscard]] double sphere_coverage(std::span<const Eigen::Vector3d> points_uT,
                                     const Eigen::Vector3d& hard_iron_uT,
                                     const Eigen::Matrix3d& soft_iron, int bands = 8,
                                     int sectors = 16);

/// Thickness of the point cloud: sqrt(smallest / largest eigenvalue) of its covariance.
/// ~0 for points on one plane (rotation about one axis only: a car on level ground).
[[nodiscard]] double planarity_ratio(std::span<const Eigen::Vector3d> points);

struct RadialResidual {
  double rms_uT = 0.0;
  double rms_percent = 0.0;     ///< rms_uT / field_uT * 100
  double max_abs_percent = 0.0;
};
/// | soft_iron (h - hard_iron) | - field_uT over the points.
[[nodiscard]] RadialResidual radial_residual(std::span<const Eigen::Vector3d> points_uT,
                                             const Eigen::Vector3d& hard_iron_uT,
                                             const Eigen::Matrix3d& soft_iron, double field_uT);

/// Fraction of `bins` equal heading sectors hit by the 2-D vectors' angles.
[[nodiscard]] double heading_coverage(std::span<const Eigen::Vector2d> vectors, int bins = 36);

}  // namespace bbx::calib
