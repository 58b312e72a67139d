#pragma once
// Ceres cost functions of the calibration fits. Each one mirrors the equation above it.
// Internal to libs/calib: it needs Ceres, a PRIVATE dependency, so it is not a public header (the
// *_fit.cpp files and the calib tests include it from libs/calib/src).
#include <cmath>
#include <cstddef>
#include <span>

#include <Eigen/Core>
#include <ceres/autodiff_cost_function.h>
#include <ceres/cost_function.h>
#include <Eigen/Eigenvalues>

namespace bbx::calib::cost {

/// thesis 2.16 in SI form, one static reading a (m/s^2):
///   e = sum_k ((a_k - offset_k) * scale_k / g)^2 - 1
/// (the thesis writes (a_k - delta_k) / (1/m_k); scale_k here is dimensionless, m_k * g).
struct AccelAxisNormCost {
  AccelAxisNormCost(const Eigen::Vector3d& reading_mps2, double gravity_mps2)
      : a(reading_mps2), g(gravity_mps2) {}
  template <typename T>
  bool operator()(const T* offset, const T* scale, T* residual) const {
    T sum(0.0);
    for (int k = 0; k < 3; ++k) {
      const T c = (T(a[k]) - offset[k]) * scale[k] / T(g);
      sum += c * c;
    }
    residual[0] = sum - T(1.0);
    return true;
  }
  static ceres::CostFunction* Create(const Eigen::Vector3d& reading_mps2, double gravity_mps2) {
    return new ceres::AutoDiffCostFunction<AccelAxisNormCost, 1, 3, 3>(
        new AccelAxisNormCost(reading_mps2, gravity_mps2));
  }
  Eigen::Vector3d a;
  double g;
};

/// Extended model with three non-orthogonality terms (imu_tk-style), one static reading:
///   c = M (a - offset),  M = [[s_x, n_xy, n_xz], [0, s_y, n_yz], [0, 0, s_z]]
///   e = |c|^2 / g^2 - 1
/// tri = {s_x, s_y, s_z, n_xy, n_xz, n_yz}.
struct AccelMisalignedNormCost {
  AccelMisalignedNormCost(const Eigen::Vector3d& reading_mps2, double gravity_mps2)
      : a(reading_mps2), g(gravity_mps2) {}
  template <typename T>
  bool operator()(const T* offset, const T* tri, T* residual) const {
    const T dx = T(a[0]) - offset[0];
    const T dy = T(a[1]) - offset[1];
    const T dz = T(a[2]) - offset[2];
    const T cx = tri[0] * dx + tri[3] * dy + tri[4] * dz;
    const T cy = tri[1] * dy + tri[5] * dz;
    const T cz = tri[2] * dz;
    residual[0] = (cx * cx + cy * cy + cz * cz) / T(g * g) - T(1.0);
    return true;
  }
  static ceres::CostFunction* Create(const Eigen::Vector3d& reading_mps2, double gravity_mps2) {
    return new ceres::AutoDiffCostFunction<AccelMisalignedNormCost, 1, 3, 6>(
        new AccelMisalignedNormCost(reading_mps2, gravity_mps2));
  }
  Eigen::Vector3d a;
  double g;
};

/// Soft-iron shape of the ellipsoid fits, as MATLAB magcal names them.
enum class EllipsoidShape { eye, diag, sym };

/// Number of shape parameters: eye 1 (A = s I), diag 3, sym 6 (a11 a22 a33 a12 a13 a23).
[[nodiscard]] constexpr int shape_parameter_count(EllipsoidShape s) {
  return s == EllipsoidShape::eye ? 1 : (s == EllipsoidShape::diag ? 3 : 6);
}

/// A(theta) for the shapes above.
[[nodiscard]] inline Eigen::Matrix3d shape_matrix(EllipsoidShape s, const double* theta) {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  switch (s) {
    case EllipsoidShape::eye: A = theta[0] * Eigen::Matrix3d::Identity(); break;
    case EllipsoidShape::diag: A.diagonal() << theta[0], theta[1], theta[2]; break;
    case EllipsoidShape::sym:
      A << theta[0], theta[3], theta[4],
           theta[3], theta[1], theta[5],
           theta[4], theta[5], theta[2];
      break;
  }
  return A;
}

/// Radial residual of all points on a unit sphere after correction (magcal model,
/// thesis 2.21 with W^-1 = A symmetric), on centred and scaled points x_i = (h_i - mean) / scale:
///   r_i = |A (x_i - c)| - 1
/// One residual block for all N points, with analytic Jacobians, so the dense solver sees one
/// N x (3+k) block (fast for 10k points). Parameter block: {c_x, c_y, c_z, theta...}.
/// The points are normalised on the fly (no copy); they must outlive the cost function.
class EllipsoidRadialCost final : public ceres::CostFunction {
 public:
  EllipsoidRadialCost(std::span<const Eigen::Vector3d> points, EllipsoidShape shape,
                      const Eigen::Vector3d& mean = Eigen::Vector3d::Zero(), double scale = 1.0)
      : points_(points), shape_(shape), mean_(mean), inv_scale_(1.0 / scale) {
    set_num_residuals(static_cast<int>(points.size()));
    mutable_parameter_block_sizes()->push_back(3 + shape_parameter_count(shape));
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const int cols = 3 + shape_parameter_count(shape_);
    const double* p = parameters[0];
    const Eigen::Vector3d c(p[0], p[1], p[2]);
    const Eigen::Matrix3d A = shape_matrix(shape_, p + 3);
    double row[9];
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const bool want_j = jacobians != nullptr && jacobians[0] != nullptr;
      residuals[i] = point(c, A, i, want_j ? row : nullptr);
      if (!want_j) continue;
      double* J = jacobians[0] + static_cast<std::ptrdiff_t>(i) * cols;
      for (int col = 0; col < cols; ++col) J[col] = row[col];
    }
    return true;
  }

  /// J'J at `params`, accumulated point by point (no N x (3+k) storage), for the
  /// conditioning gate.
  [[nodiscard]] Eigen::MatrixXd normal_matrix(const double* params) const {
    const int cols = 3 + shape_parameter_count(shape_);
    Eigen::Matrix<double, 9, 9> N = Eigen::Matrix<double, 9, 9>::Zero();
    Eigen::Matrix<double, 9, 1> row = Eigen::Matrix<double, 9, 1>::Zero();
    const Eigen::Vector3d c(params[0], params[1], params[2]);
    const Eigen::Matrix3d A = shape_matrix(shape_, params + 3);
    for (std::size_t i = 0; i < points_.size(); ++i) {
      (void)point(c, A, i, row.data());
      N.noalias() += row * row.transpose();
    }
    return N.topLeftCorner(cols, cols);
  }

  [[nodiscard]] std::size_t size() const { return points_.size(); }
  [[nodiscard]] int parameter_count() const { return 3 + shape_parameter_count(shape_); }
  [[nodiscard]] EllipsoidShape shape() const { return shape_; }

  /// Residual of point i; if jrow is given, its Jacobian row:
  /// d|w|/dw = w/n; dw/dc = -A; dw/dtheta_j = E_j u.
  double point(const Eigen::Vector3d& c, const Eigen::Matrix3d& A, std::size_t i,
               double* jrow) const {
    const Eigen::Vector3d u = (points_[i] - mean_) * inv_scale_ - c;
    const Eigen::Vector3d w = A * u;
    const double n = w.norm();
    if (jrow != nullptr) {
      const Eigen::Vector3d g = n > 0.0 ? Eigen::Vector3d(w / n) : Eigen::Vector3d::Zero();
      const Eigen::Vector3d dc = -(A.transpose() * g);
      jrow[0] = dc[0];
      jrow[1] = dc[1];
      jrow[2] = dc[2];
      switch (shape_) {
        case EllipsoidShape::eye: jrow[3] = g.dot(u); break;
        case EllipsoidShape::diag:
          jrow[3] = g[0] * u[0];
          jrow[4] = g[1] * u[1];
          jrow[5] = g[2] * u[2];
          break;
        case EllipsoidShape::sym:
          jrow[3] = g[0] * u[0];
          jrow[4] = g[1] * u[1];
          jrow[5] = g[2] * u[2];
          jrow[6] = g[0] * u[1] + g[1] * u[0];
          jrow[7] = g[0] * u[2] + g[2] * u[0];
          jrow[8] = g[1] * u[2] + g[2] * u[1];
          break;
      }
    }
    return n - 1.0;
  }

 private:
  std::span<const Eigen::Vector3d> points_;
  EllipsoidShape shape_;
  Eigen::Vector3d mean_;
  double inv_scale_;
};

/// One point's radial residual r_i = |A (x_i - c)| - 1 as its own residual block, the
/// Ceres-idiomatic shape: the problem is then sum_i rho(r_i^2) for any ceres::LossFunction rho
/// (a robust loss down-weights outliers, which the compressed form below cannot express).
/// Analytic Jacobian (EllipsoidRadialCost::point). `all` must outlive the cost function.
class EllipsoidPointCost final : public ceres::CostFunction {
 public:
  EllipsoidPointCost(const EllipsoidRadialCost& all, std::size_t i) : all_(all), i_(i) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->push_back(all.parameter_count());
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double* p = parameters[0];
    const Eigen::Vector3d c(p[0], p[1], p[2]);
    const Eigen::Matrix3d A = shape_matrix(all_.shape(), p + 3);
    const bool want_j = jacobians != nullptr && jacobians[0] != nullptr;
    residuals[0] = all_.point(c, A, i_, want_j ? jacobians[0] : nullptr);
    return std::isfinite(residuals[0]);
  }

 private:
  const EllipsoidRadialCost& all_;
  std::size_t i_;
};

/// The same least-squares problem as EllipsoidRadialCost, handed to Ceres in compressed form.
/// Levenberg-Marquardt uses the Jacobian J only through J'J (step, model decrease, Jacobi
/// scaling) and J'r (gradient), and the residuals only through r'r (cost). With
/// J'J = V L V' and R = L^(1/2) V' (so R'R = J'J), the m+1 residuals
///   r~ = [ L^(-1/2) V' J'r ; sqrt(r'r - |L^(-1/2) V' J'r|^2) ],  J~ = [ R ; 0 ]
/// give J~'J~ = J'J, J~'r~ = J'r and |r~|^2 = r'r, i.e. exactly the same LM iterates, while the
/// solver stores an (m+1) x m Jacobian instead of N x m (m = 3 + shape parameters). The sums run
/// over all N points in one pass per evaluation. Cost-only evaluations (trial steps, where Ceres
/// asks for no Jacobian) return [0 ... 0, sqrt(r'r)], which has the same cost.
class EllipsoidRadialNormalCost final : public ceres::CostFunction {
 public:
  explicit EllipsoidRadialNormalCost(const EllipsoidRadialCost& full) : full_(full) {
    set_num_residuals(full.parameter_count() + 1);
    mutable_parameter_block_sizes()->push_back(full.parameter_count());
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const int m = full_.parameter_count();
    const double* p = parameters[0];
    const Eigen::Vector3d c(p[0], p[1], p[2]);
    const Eigen::Matrix3d A = shape_matrix(full_shape(), p + 3);
    const bool want_j = jacobians != nullptr && jacobians[0] != nullptr;
    double rr = 0.0;
    if (!want_j) {
      // Cost-only evaluation (trial steps): Ceres uses just |r~|^2 = r'r here.
      for (std::size_t i = 0; i < full_.size(); ++i) {
        const double r = full_.point(c, A, i, nullptr);
        rr += r * r;
      }
      if (!std::isfinite(rr)) return false;
      for (int k = 0; k < m; ++k) residuals[k] = 0.0;
      residuals[m] = std::sqrt(rr);
      return true;
    }
    Eigen::Matrix<double, 9, 9> JtJ = Eigen::Matrix<double, 9, 9>::Zero();
    Eigen::Matrix<double, 9, 1> Jtr = Eigen::Matrix<double, 9, 1>::Zero();
    Eigen::Matrix<double, 9, 1> row = Eigen::Matrix<double, 9, 1>::Zero();
    for (std::size_t i = 0; i < full_.size(); ++i) {
      const double r = full_.point(c, A, i, row.data());
      JtJ.noalias() += row * row.transpose();
      Jtr += r * row;
      rr += r * r;
    }
    if (!std::isfinite(rr)) return false;
    const Eigen::MatrixXd N = JtJ.topLeftCorner(m, m);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(N);
    if (es.info() != Eigen::Success) return false;
    const Eigen::VectorXd lambda = es.eigenvalues();
    const double floor = lambda.maxCoeff() * 1e-15;
    Eigen::VectorXd z = es.eigenvectors().transpose() * Jtr.head(m);
    Eigen::VectorXd sqrt_l(m);
    for (int k = 0; k < m; ++k) {
      sqrt_l[k] = lambda[k] > floor ? std::sqrt(lambda[k]) : 0.0;
      z[k] = sqrt_l[k] > 0.0 ? z[k] / sqrt_l[k] : 0.0;
    }
    for (int k = 0; k < m; ++k) residuals[k] = z[k];
    residuals[m] = std::sqrt(std::max(0.0, rr - z.squaredNorm()));
    {
      const Eigen::MatrixXd R = sqrt_l.asDiagonal() * es.eigenvectors().transpose();
      double* J = jacobians[0];
      for (int r = 0; r < m; ++r) {
        for (int col = 0; col < m; ++col) J[r * m + col] = R(r, col);
      }
      for (int col = 0; col < m; ++col) J[m * m + col] = 0.0;
    }
    return true;
  }

 private:
  [[nodiscard]] EllipsoidShape full_shape() const { return full_.shape(); }
  const EllipsoidRadialCost& full_;
};

}  // namespace bbx::calib::cost
