#pragma once
// Magnetometer hard/soft-iron calibration (thesis 2.2.3, Appendix A). Correction model (uT,
// AK8963 frame, ASA already applied by the parser):
//   corrected_uT = soft_iron * (raw_uT - hard_iron_uT),  |corrected_uT| ~= field_uT
// Methods: min/max (thesis 2.22, thesis 2.23, thesis 2.24, thesis 2.25), the axis-aligned least
// squares of Appendix A
// (`calibracao_lq`, with its scale step fixed), an ellipsoid fit equivalent to MATLAB magcal's
// 'eye'/'diag'/'sym' models (closed-form algebraic fit refined with Ceres) with an 'auto' choice,
// and a 2-D horizontal fit for car-like data (rotation about the vertical only).
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <bbx/calib/fit_report.hpp>

namespace bbx::calib {

struct MagFitParams {
  /// Expected local field intensity (e.g. from a geomagnetic model); when set, the fitted
  /// field must be within a factor `expected_field_factor` of it instead of the range below.
  std::optional<double> expected_field_uT;
  double expected_field_factor = 1.5;
  double min_field_uT = 22.0;   ///< Earth's surface field range (about 22-67 uT)
  double max_field_uT = 67.0;
  double max_hard_iron_uT = 300.0;   ///< |hard iron| bound per axis (AK8963 range 4912 uT)
  double max_eigen_ratio = 3.0;      ///< largest/smallest eigenvalue of soft_iron
  double min_coverage = 0.5;         ///< fraction of the 128 equal-area sphere bins hit
  double min_planarity = 0.15;       ///< below this the data is car-like (near one plane)
  double max_residual_percent = 5.0; ///< RMS of |corrected| - field, % of field
  double max_condition_number = 1.0e4;  ///< of J^T J at the solution (normalised units)
  std::size_t min_samples = 100;
  /// Loss on each point's radial residual in the ellipsoid refinement: "none" (least squares),
  /// "huber" or "cauchy" (Ceres HuberLoss / CauchyLoss). robust_loss_scale is where the loss
  /// starts to down-weight, as a fraction of the fitted field (0.05: residuals beyond 5 % of the
  /// field count less, so a few disturbed samples cannot pull the fit); range (0, 1].
  std::string robust_loss = "none";
  double robust_loss_scale = 0.05;
  // 2-D horizontal fit
  double min_heading_coverage = 0.8;    ///< fraction of 36 ten-degree heading sectors hit
  double min_horizontal_field_uT = 5.0;
  [[nodiscard]] std::vector<std::string> validate() const;
};

struct MagFitResult {
  Eigen::Vector3d hard_iron_uT = Eigen::Vector3d::Zero();
  Eigen::Matrix3d soft_iron = Eigen::Matrix3d::Identity();
  double field_uT = 0.0;  ///< radius of the corrected sphere (2-D fit: horizontal intensity)
  FitReport report;
};

struct MinMax {
  Eigen::Vector3d min_uT = Eigen::Vector3d::Zero();
  Eigen::Vector3d max_uT = Eigen::Vector3d::Zero();
};
[[nodiscard]] MinMax compute_min_max(std::span<const Eigen::Vector3d> points_uT);

/// thesis 2.22, thesis 2.23, thesis 2.24, thesis 2.25 from the six extremes alone (e.g. the
/// `#[f f]#` record): V = (max+min)/2,
/// delta = (max-min)/2, W^-1 = diag(mean(delta)/delta), field = mean(delta). Only the gates that
/// need no samples are evaluated (plausibility).
[[nodiscard]] MagFitResult fit_mag_minmax(const MinMax& extremes, const MagFitParams& params = {});
/// Same, from samples, with every gate evaluated on them.
[[nodiscard]] MagFitResult fit_mag_minmax(std::span<const Eigen::Vector3d> points_uT,
                                          const MagFitParams& params = {});

/// The published algebra of Appendix A, `calibracao_lq`, kept as is:
///   Y = -hx^2, PSI = [hy^2 hz^2 hx hy hz 1], TETA = (PSI'PSI)^-1 PSI' Y = [a b c d e f]
///   xc = -c/2, yc = -d/(2a), zc = -e/(2b), xrq = xc^2 + a yc^2 + b zc^2 - f,
///   yrq = xrq/a, zrq = xrq/b, h_sc = diag(1/xrq, 1/yrq, 1/zrq)   (the published scale)
struct LqTerms {
  Eigen::Matrix<double, 6, 1> teta = Eigen::Matrix<double, 6, 1>::Zero();  ///< a b c d e f
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();                        ///< xc yc zc
  Eigen::Vector3d radius_sq = Eigen::Vector3d::Zero();                     ///< xrq yrq zrq
  Eigen::Matrix3d published_scale = Eigen::Matrix3d::Zero();               ///< diag(1/r^2)
};
/// Throws std::invalid_argument with fewer than 6 points or a rank-deficient PSI.
[[nodiscard]] LqTerms lq_terms(std::span<const Eigen::Vector3d> points);

/// Appendix A fit with the scale step fixed: r_k = sqrt(rq_k), scale_k = mean(r) / r_k
/// (the published 1/r_k^2 does not map the ellipsoid onto a sphere; see
/// docs/calibration-file.md), field = mean(r), consistent with thesis 2.23,
/// thesis 2.24, thesis 2.25.
[[nodiscard]] MagFitResult fit_mag_lq(std::span<const Eigen::Vector3d> points_uT,
                                      const MagFitParams& params = {});

/// Ellipsoid fit, magcal-equivalent: shape "eye" (offset + radius), "diag", "sym" (symmetric
/// soft iron) or "auto" (the shape with the lowest BIC among the three). soft_iron is
/// normalised to det = 1 and field_uT is the sphere radius after correction.
[[nodiscard]] MagFitResult fit_mag_ellipsoid(std::span<const Eigen::Vector3d> points_uT,
                                             const std::string& shape = "sym",
                                             const MagFitParams& params = {});

/// 2-D horizontal hard/soft-iron fit for data rotated about one axis only (car-like): an
/// ellipse in the plane of the data. The hard-iron component along the plane normal and the
/// soft iron along it cannot be observed: they are set to 0 and 1, and field_uT is the
/// horizontal intensity. Labelled "2d_horizontal" in the report.
[[nodiscard]] MagFitResult fit_mag_2d(std::span<const Eigen::Vector3d> points_uT,
                                      const MagFitParams& params = {});

/// Evaluates the 3-D data and plausibility gates of a finished fit on its samples and appends
/// them (and the matching quality figures) to result.report. Used by every 3-D method.
void add_mag_gates(std::span<const Eigen::Vector3d> points_uT, const MagFitParams& params,
                   MagFitResult& result);

}  // namespace bbx::calib
