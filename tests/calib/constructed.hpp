#pragma once
// Constructed inputs with explicit, known parameters for the exact-math tests (no noise unless a
// seeded generator is asked for).
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

namespace bbx::calib::test {

/// n unit vectors on a Fibonacci sphere (deterministic, near-uniform).
inline std::vector<Eigen::Vector3d> fibonacci_sphere(int n) {
  std::vector<Eigen::Vector3d> out;
  const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n;
    const double r = std::sqrt(1.0 - z * z);
    out.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  return out;
}

/// Points h = W * (B u) + V on the ellipsoid of a sensor with soft iron W and hard iron V.
inline std::vector<Eigen::Vector3d> distorted_sphere(const std::vector<Eigen::Vector3d>& dirs,
                                                     double radius, const Eigen::Matrix3d& W,
                                                     const Eigen::Vector3d& V,
                                                     double noise = 0.0, std::uint32_t seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<Eigen::Vector3d> out;
  for (const auto& u : dirs) {
    Eigen::Vector3d h = W * (radius * u) + V;
    if (noise > 0.0) h += noise * Eigen::Vector3d(n01(rng), n01(rng), n01(rng));
    out.push_back(h);
  }
  return out;
}

/// Symmetric square root of an SPD matrix (to build the gauge-free truth of a soft-iron fit).
inline Eigen::Matrix3d sqrtm_spd(const Eigen::Matrix3d& R) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(R);
  return es.eigenvectors() * es.eigenvalues().cwiseSqrt().asDiagonal() *
         es.eigenvectors().transpose();
}

/// The symmetric, det-1 correction a 'sym' fit must return for distortion W (gauge-free):
/// A = (W W^T)^(-1/2) / det(...)^(1/3).
inline Eigen::Matrix3d sym_correction_truth(const Eigen::Matrix3d& W) {
  const Eigen::Matrix3d A = sqrtm_spd((W * W.transpose()).inverse());
  return A / std::cbrt(A.determinant());
}

}  // namespace bbx::calib::test
