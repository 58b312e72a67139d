// Accelerometer nonlinear least squares, thesis 2.14, thesis 2.15, thesis 2.16, thesis 2.17
// (Appendix A, leastSquareFun), solved
// with Ceres Levenberg-Marquardt; optional misalignment model (3 non-orthogonality terms).
#include <bbx/calib/accel_fit.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <ceres/ceres.h>

#include "cost_functions.hpp"
#include <bbx/calib/mag_fit.hpp>

namespace bbx::calib {

namespace {

constexpr double mg_per_mps2 = 1000.0 / imu::standard_gravity_mps2;

ceres::Solver::Options lm_options() {
  ceres::Solver::Options o;
  o.minimizer_type = ceres::TRUST_REGION;
  o.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  o.linear_solver_type = ceres::DENSE_QR;
  o.max_num_iterations = 200;
  o.function_tolerance = 1e-14;
  o.parameter_tolerance = 1e-14;
  o.gradient_tolerance = 1e-16;
  o.num_threads = 1;
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  return o;
}

// Condition number of J'J at the solution, with offsets expressed in g so that all parameters
// are dimensionless and of order one.
double condition_number(ceres::Problem& problem, double gravity_mps2, int n_offset) {
  ceres::CRSMatrix crs;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), nullptr, nullptr, nullptr, &crs);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r) {
    for (int k = crs.rows[static_cast<std::size_t>(r)]; k < crs.rows[static_cast<std::size_t>(r) + 1]; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      J(r, crs.cols[kk]) = crs.values[kk];
    }
  }
  J.leftCols(n_offset) *= gravity_mps2;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(J.transpose() * J, Eigen::EigenvaluesOnly);
  const double lmin = es.eigenvalues()[0];
  return lmin > 0.0 ? es.eigenvalues()[es.eigenvalues().size() - 1] / lmin
                    : std::numeric_limits<double>::infinity();
}

// Initial guess from the axis-aligned quadric (Appendix A algebra, shared with the
// magnetometer): centre = offset, radius_k = g / scale_k. Falls back to the datasheet scale
// (offset 0, scale 1 in SI) when the data cannot support it.
void initial_guess(std::span<const Eigen::Vector3d> a, double g, Eigen::Vector3d& offset,
                   Eigen::Vector3d& scale) {
  offset.setZero();
  scale.setOnes();
  try {
    const LqTerms t = lq_terms(a);
    if ((t.radius_sq.array() > 0.0).all() && t.radius_sq.allFinite() && t.centre.allFinite()) {
      const Eigen::Vector3d r = t.radius_sq.cwiseSqrt();
      const Eigen::Vector3d s = Eigen::Vector3d::Constant(g).cwiseQuotient(r);
      if ((s.array() > 0.5).all() && (s.array() < 2.0).all() && t.centre.norm() < g) {
        offset = t.centre;
        scale = s;
      }
    }
  } catch (const std::invalid_argument&) {
    // Rank-deficient poses: keep the datasheet guess.
  }
}

}  // namespace

AccelFitResult fit_accel_lsq(std::span<const Eigen::Vector3d> static_mps2,
                             const AccelFitParams& params) {
  if (const auto errors = params.validate(); !errors.empty()) {
    throw std::invalid_argument("AccelFitParams: " + errors.front());
  }
  AccelFitResult r;
  r.report.method = "lsq";
  const std::size_t distinct = count_distinct_poses(static_mps2, params.distinct_pose_min_angle_deg);
  std::string model = params.model;
  if (model == "auto") {
    model = distinct >= params.auto_misalignment_min_poses ? "misalignment" : "axis";
  }
  r.report.model = model;
  auto& q = r.report.quality;
  auto& g = r.report.gates;
  q["readings"] = static_cast<double>(static_mps2.size());
  q["distinct_poses"] = static_cast<double>(distinct);
  const std::size_t need =
      model == "misalignment" ? params.min_poses_misalignment : params.min_poses_axis;
  g.push_back(gate_at_least("accel.poses", static_cast<double>(distinct), static_cast<double>(need),
                            "poses",
                            "too few distinct static orientations: hold the sensor still in more "
                            "orientations (all six faces up, plus tilted poses for misalignment)"));
  const NormError before = accel_norm_error(static_mps2, Eigen::Vector3d::Zero(),
                                            Eigen::Matrix3d::Identity(), params.gravity_mps2);
  q["norm_error_rms_before_mg"] = before.rms_mg;
  q["norm_error_max_before_mg"] = before.max_abs_mg;
  if (static_mps2.size() < 6) {
    g.push_back(gate_true("accel.converged", false, "fewer readings than parameters"));
    return r;
  }

  Eigen::Vector3d offset;
  Eigen::Vector3d scale;
  initial_guess(static_mps2, params.gravity_mps2, offset, scale);
  q["initial_offset_max_mg"] = offset.cwiseAbs().maxCoeff() * mg_per_mps2;

  ceres::Solver::Summary summary;
  double cond = std::numeric_limits<double>::infinity();
  {
    ceres::Problem problem;
    for (const auto& a : static_mps2) {
      problem.AddResidualBlock(cost::AccelAxisNormCost::Create(a, params.gravity_mps2), nullptr,
                               offset.data(), scale.data());
    }
    ceres::Solve(lm_options(), &problem, &summary);
    if (model == "axis") cond = condition_number(problem, params.gravity_mps2, 3);
  }
  r.offset_mps2 = offset;
  r.matrix = scale.asDiagonal();
  if (model == "misalignment" && summary.IsSolutionUsable()) {
    std::array<double, 6> tri{scale[0], scale[1], scale[2], 0.0, 0.0, 0.0};
    ceres::Problem problem;
    for (const auto& a : static_mps2) {
      problem.AddResidualBlock(cost::AccelMisalignedNormCost::Create(a, params.gravity_mps2),
                               nullptr, offset.data(), tri.data());
    }
    ceres::Solve(lm_options(), &problem, &summary);
    cond = condition_number(problem, params.gravity_mps2, 3);
    r.offset_mps2 = offset;
    r.matrix << tri[0], tri[3], tri[4], 0.0, tri[1], tri[5], 0.0, 0.0, tri[2];
  }
  const bool converged =
      summary.IsSolutionUsable() && summary.termination_type == ceres::CONVERGENCE;
  q["iterations"] = static_cast<double>(summary.iterations.size());
  q["final_cost"] = summary.final_cost;
  q["condition_number"] = cond;
  const NormError after =
      accel_norm_error(static_mps2, r.offset_mps2, r.matrix, params.gravity_mps2);
  q["norm_error_rms_after_mg"] = after.rms_mg;
  q["norm_error_max_after_mg"] = after.max_abs_mg;
  const double off_mg = r.offset_mps2.cwiseAbs().maxCoeff() * mg_per_mps2;
  const double scale_err = (r.matrix.diagonal().array() - 1.0).abs().maxCoeff();
  Eigen::Matrix3d off = r.matrix;
  off.diagonal().setZero();
  const double cross = off.cwiseAbs().maxCoeff();
  q["offset_max_mg"] = off_mg;
  q["scale_error_max"] = scale_err;
  q["cross_axis_max"] = cross;
  g.push_back(gate_true("accel.converged", converged,
                        "the solver did not converge: collect more distinct static poses"));
  g.push_back(gate_at_most("accel.conditioning", cond, params.max_condition_number, "",
                           "the poses do not determine all parameters: add poses with each "
                           "axis up and down"));
  g.push_back(gate_at_most("accel.offset", off_mg, params.max_offset_mg, "mg",
                           "offset implausibly large: check the scale code and the data"));
  g.push_back(gate_at_most("accel.scale", scale_err, params.max_scale_error, "",
                           "scale implausible: check the full-scale code and the data"));
  g.push_back(gate_at_most("accel.cross_axis", cross, params.max_cross_axis, "",
                           "non-orthogonality implausible: poses may not have been static"));
  g.push_back(gate_at_most("accel.residual", after.rms_mg, params.max_norm_error_rms_mg, "mg",
                           "|a| is not constant after correction: some poses were not static"));
  return r;
}

}  // namespace bbx::calib
