// Ellipsoid magnetometer fit equivalent to MATLAB magcal ('eye', 'diag', 'sym', 'auto'):
// a closed-form algebraic fit of x'Qx + p'x = 1 on centred, scaled data, then a Ceres
// Levenberg-Marquardt refinement of the radial residual |A (x - c)| - 1 (cost_functions.hpp).
#include <bbx/calib/mag_fit.hpp>

#include <cmath>
#include <deque>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <ceres/ceres.h>

#include "cost_functions.hpp"

namespace bbx::calib {

namespace {

using cost::EllipsoidShape;

struct UnitFit {
  bool ok = false;
  std::string failure;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // in normalised coordinates
  Eigen::Matrix3d A = Eigen::Matrix3d::Identity();   // |A (x - c)| = 1
  bool converged = false;
  int iterations = 0;
  double final_cost = 0.0;
  double rss = 0.0;  // sum of squared radial residuals at the solution (no loss applied)
  double condition_number = std::numeric_limits<double>::infinity();
  double closed_form_condition = std::numeric_limits<double>::infinity();
};

// Quadratic-part regressors of each shape (the linear part x, y, z follows them).
int quad_terms(EllipsoidShape s) { return cost::shape_parameter_count(s); }

void regressors(EllipsoidShape s, const Eigen::Vector3d& x, double* row) {
  switch (s) {
    case EllipsoidShape::eye: row[0] = x.squaredNorm(); break;
    case EllipsoidShape::diag:
      row[0] = x.x() * x.x();
      row[1] = x.y() * x.y();
      row[2] = x.z() * x.z();
      break;
    case EllipsoidShape::sym:
      row[0] = x.x() * x.x();
      row[1] = x.y() * x.y();
      row[2] = x.z() * x.z();
      row[3] = 2.0 * x.x() * x.y();
      row[4] = 2.0 * x.x() * x.z();
      row[5] = 2.0 * x.y() * x.z();
      break;
  }
  const int k = quad_terms(s);
  row[k] = x.x();
  row[k + 1] = x.y();
  row[k + 2] = x.z();
}

// Symmetric square root of a positive-definite matrix.
Eigen::Matrix3d sqrtm_spd(const Eigen::Matrix3d& R) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(R);
  return es.eigenvectors() * es.eigenvalues().cwiseSqrt().asDiagonal() *
         es.eigenvectors().transpose();
}

std::vector<double> shape_params(EllipsoidShape s, const Eigen::Matrix3d& A) {
  switch (s) {
    case EllipsoidShape::eye: return {A.trace() / 3.0};
    case EllipsoidShape::diag: return {A(0, 0), A(1, 1), A(2, 2)};
    case EllipsoidShape::sym: return {A(0, 0), A(1, 1), A(2, 2), A(0, 1), A(0, 2), A(1, 2)};
  }
  return {};
}

/// Ceres loss for params.robust_loss on residuals in units of the (unit) radius; nullptr = none.
ceres::LossFunction* make_loss(const MagFitParams& params) {
  if (params.robust_loss == "huber") return new ceres::HuberLoss(params.robust_loss_scale);
  if (params.robust_loss == "cauchy") return new ceres::CauchyLoss(params.robust_loss_scale);
  return nullptr;
}

UnitFit fit_unit(std::span<const Eigen::Vector3d> h, const Eigen::Vector3d& mean, double s,
                 EllipsoidShape shape, const MagFitParams& fit_params) {
  UnitFit f;
  const int k = quad_terms(shape);
  const int m = k + 3;
  // Closed form: least squares of q(x)' theta = 1 through the normal equations.
  Eigen::MatrixXd N = Eigen::MatrixXd::Zero(m, m);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(m);
  Eigen::Matrix<double, 9, 1> row;
  for (const auto& hp : h) {
    regressors(shape, (hp - mean) / s, row.data());
    const auto r = row.head(m);
    N.selfadjointView<Eigen::Lower>().rankUpdate(r);
    rhs += r;
  }
  N = N.selfadjointView<Eigen::Lower>();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> nes(N, Eigen::EigenvaluesOnly);
  const double lmin = nes.eigenvalues()[0];
  f.closed_form_condition =
      lmin > 0.0 ? nes.eigenvalues()[m - 1] / lmin : std::numeric_limits<double>::infinity();
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(N);
  if (ldlt.info() != Eigen::Success || !(lmin > 0.0)) {
    f.failure = "algebraic fit singular (data do not determine an ellipsoid)";
    return f;
  }
  const Eigen::VectorXd theta = ldlt.solve(rhs);
  Eigen::Matrix3d Q = cost::shape_matrix(shape, theta.data());
  const Eigen::Vector3d p = theta.segment<3>(k);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> qes(Q, Eigen::EigenvaluesOnly);
  if (!(qes.eigenvalues()[0] > 0.0)) {
    f.failure = "algebraic fit is not an ellipsoid (quadric not positive definite)";
    return f;
  }
  // x'Qx + p'x = 1  <=>  (x-c)'Q(x-c) = 1 + c'Qc with c = -Q^-1 p / 2.
  const Eigen::Vector3d c = -0.5 * Q.ldlt().solve(p);
  const double kk = 1.0 + c.dot(Q * c);
  if (!(kk > 0.0)) {
    f.failure = "algebraic fit is an empty ellipsoid";
    return f;
  }
  const Eigen::Matrix3d A0 = sqrtm_spd(Q / kk);

  // Refinement of the geometric (radial) residual.
  std::vector<double> params{c.x(), c.y(), c.z()};
  for (double v : shape_params(shape, A0)) params.push_back(v);
  // Two forms of the same radial least squares, one seam (tested against each other and the
  // plain N-residual block in mag_ellipsoid_test.cpp): with a robust loss, one residual block
  // per point (cost::EllipsoidPointCost) under the loss; without one, the exactly equivalent
  // compressed normal-equations form (cost::EllipsoidRadialNormalCost), which keeps the 10k-point
  // fit within its 5 ms budget (bench/README.md: the per-point form took about twice as long).
  const cost::EllipsoidRadialCost full(h, shape, mean, s);
  const bool per_point = fit_params.robust_loss != "none";
  std::deque<cost::EllipsoidPointCost> costs;  // stable addresses, no copies
  ceres::Problem::Options popts;
  popts.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  popts.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(popts);
  const std::unique_ptr<ceres::LossFunction> loss(make_loss(fit_params));
  cost::EllipsoidRadialNormalCost normal(full);
  if (per_point) {
    for (std::size_t i = 0; i < h.size(); ++i) costs.emplace_back(full, i);
    for (auto& point_cost : costs) problem.AddResidualBlock(&point_cost, loss.get(), params.data());
  } else {
    problem.AddResidualBlock(&normal, nullptr, params.data());
  }
  ceres::Solver::Options opts;
  opts.minimizer_type = ceres::TRUST_REGION;
  opts.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  opts.linear_solver_type = per_point ? ceres::DENSE_NORMAL_CHOLESKY : ceres::DENSE_QR;
  opts.max_num_iterations = 50;
  opts.function_tolerance = 1e-10;
  opts.parameter_tolerance = 1e-10;
  opts.gradient_tolerance = 1e-12;
  opts.num_threads = 1;
  opts.logging_type = ceres::SILENT;
  opts.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(opts, &problem, &summary);
  f.iterations = static_cast<int>(summary.iterations.size());
  f.final_cost = summary.final_cost;
  f.converged = summary.IsSolutionUsable() && summary.termination_type == ceres::CONVERGENCE;

  f.centre = Eigen::Vector3d(params[0], params[1], params[2]);
  f.A = cost::shape_matrix(shape, params.data() + 3);
  for (std::size_t i = 0; i < h.size(); ++i) {
    const double r = full.point(f.centre, f.A, i, nullptr);
    f.rss += r * r;
  }

  // Conditioning of J'J at the solution (parameters are dimensionless here).
  const Eigen::MatrixXd JtJ = full.normal_matrix(params.data());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> jes(JtJ, Eigen::EigenvaluesOnly);
  const double jmin = jes.eigenvalues()[0];
  f.condition_number =
      jmin > 0.0 ? jes.eigenvalues()[m - 1] / jmin : std::numeric_limits<double>::infinity();
  f.ok = true;
  return f;
}

EllipsoidShape parse_shape(const std::string& s) {
  if (s == "eye") return EllipsoidShape::eye;
  if (s == "diag") return EllipsoidShape::diag;
  if (s == "sym") return EllipsoidShape::sym;
  throw std::invalid_argument("ellipsoid shape must be eye, diag, sym or auto (got '" + s + "')");
}

MagFitResult fit_one(std::span<const Eigen::Vector3d> points_uT, EllipsoidShape shape,
                     const std::string& shape_name, const MagFitParams& params, double* bic) {
  // Normalise: centre on the mean, scale by the RMS radius (conditioning of the algebra).
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& h : points_uT) mean += h;
  mean /= static_cast<double>(points_uT.size());
  double ss = 0.0;
  for (const auto& h : points_uT) ss += (h - mean).squaredNorm();
  const double s = std::sqrt(ss / static_cast<double>(points_uT.size()));
  if (!(s > 0.0)) throw std::invalid_argument("magnetometer data have no spread");
  const UnitFit f = fit_unit(points_uT, mean, s, shape, params);
  MagFitResult r;
  r.report.method = "ellipsoid";
  r.report.model = shape_name;
  auto& q = r.report.quality;
  q["closed_form_condition_number"] = f.closed_form_condition;
  r.report.gates.push_back(gate_true("mag.closed_form", f.ok,
                                     f.ok ? std::string("collect data over all orientations")
                                          : f.failure + ": collect data over all orientations"));
  if (!f.ok) {
    r.soft_iron = Eigen::Matrix3d::Identity();
    r.report.gates.push_back(gate_true("mag.converged", false, "no fit"));
    add_mag_gates(points_uT, params, r);
    if (bic) *bic = std::numeric_limits<double>::infinity();
    return r;
  }
  // Back to uT: |A (x - c)| = 1 with x = (h - mean)/s  <=>  |(A/s)(h - b)| = 1, b = mean + s c.
  const Eigen::Matrix3d Ah = f.A / s;
  r.hard_iron_uT = mean + s * f.centre;
  const double det = Ah.determinant();
  r.field_uT = det > 0.0 ? std::cbrt(1.0 / det) : std::numeric_limits<double>::quiet_NaN();
  r.soft_iron = Ah * r.field_uT;  // det(soft_iron) = 1, as magcal normalises A
  q["iterations"] = f.iterations;
  q["condition_number"] = f.condition_number;
  q["final_cost"] = f.final_cost;
  r.report.gates.push_back(gate_true("mag.converged", f.converged,
                                     "the solver did not converge: collect data over all "
                                     "orientations"));
  r.report.gates.push_back(gate_at_most("mag.conditioning", f.condition_number,
                                        params.max_condition_number, "",
                                        "the fit is poorly determined by the data: rotate the "
                                        "sensor through all orientations"));
  add_mag_gates(points_uT, params, r);
  const double n = static_cast<double>(points_uT.size());
  const double p = 3.0 + cost::shape_parameter_count(shape);
  const double rss = std::max(f.rss, 1e-300);
  const double b = n * std::log(rss / n) + p * std::log(n);
  q["bic"] = b;
  if (bic) *bic = b;
  return r;
}

}  // namespace

MagFitResult fit_mag_ellipsoid(std::span<const Eigen::Vector3d> points_uT,
                               const std::string& shape, const MagFitParams& params) {
  if (const auto errors = params.validate(); !errors.empty()) {
    throw std::invalid_argument("MagFitParams: " + errors.front());
  }
  if (points_uT.size() < 10) throw std::invalid_argument("ellipsoid fit needs >= 10 points");
  if (shape != "auto") return fit_one(points_uT, parse_shape(shape), shape, params, nullptr);
  // 'auto' as magcal offers it; the choice is made by BIC so that a richer model is taken only
  // when it explains the data better than its extra parameters would by chance.
  const std::array<std::pair<EllipsoidShape, const char*>, 3> shapes{
      {{EllipsoidShape::eye, "eye"}, {EllipsoidShape::diag, "diag"}, {EllipsoidShape::sym, "sym"}}};
  MagFitResult best;
  double best_bic = std::numeric_limits<double>::infinity();
  std::map<std::string, double> bics;
  for (const auto& [s, name] : shapes) {
    double b = 0.0;
    MagFitResult r = fit_one(points_uT, s, name, params, &b);
    bics[name] = b;
    if (b < best_bic || best.report.model.empty()) {
      best_bic = b;
      best = std::move(r);
    }
  }
  for (const auto& [name, b] : bics) best.report.quality["bic_" + name] = b;
  best.report.notes.push_back("auto: chose '" + best.report.model + "' by lowest BIC");
  return best;
}

}  // namespace bbx::calib
