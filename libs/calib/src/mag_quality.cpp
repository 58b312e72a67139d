#include <bbx/calib/mag_quality.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Eigenvalues>

#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>

namespace bbx::calib {

namespace {
template <typename F>
double coverage_of(std::size_t n, F vec, int bands, int sectors) {
  if (bands < 1 || sectors < 1) return 0.0;
  std::vector<bool> hit(static_cast<std::size_t>(bands * sectors), false);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d v = vec(i);
    const double len = v.norm();
    if (!(len > 0.0)) continue;
    const Eigen::Vector3d d = v / len;
    const int b = std::clamp(static_cast<int>(std::floor((d.z() + 1.0) * 0.5 * bands)), 0, bands - 1);
    const double phi = std::atan2(d.y(), d.x());  // (-pi, pi]
    const int s = std::clamp(static_cast<int>(std::floor((phi + std::numbers::pi) / (2.0 * std::numbers::pi) * sectors)),
                             0, sectors - 1);
    hit[static_cast<std::size_t>(b * sectors + s)] = true;
  }
  const auto count = std::count(hit.begin(), hit.end(), true);
  return static_cast<double>(count) / static_cast<double>(hit.size());
}
}  // namespace

double sphere_coverage(std::span<const Eigen::Vector3d> vectors, int bands, int sectors) {
  return coverage_of(vectors.size(), [&](std::size_t i) { return vectors[i]; }, bands, sectors);
}

double sphere_coverage(std::span<const Eigen::Vector3d> points_uT, const Eigen::Vector3d& hard_iron_uT,
                       const Eigen::Matrix3d& soft_iron, int bands, int sectors) {
  return coverage_of(points_uT.size(),
                     [&](std::size_t i) -> Eigen::Vector3d { return soft_iron * (points_uT[i] - hard_iron_uT); },
                     bands, sectors);
}

double planarity_ratio(std::span<const Eigen::Vector3d> points) {
  if (points.size() < 3) return 0.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points) cov += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  const Eigen::Vector3d ev = es.eigenvalues();  // ascending
  if (!(ev[2] > 0.0)) return 0.0;
  return std::sqrt(std::max(0.0, ev[0]) / ev[2]);
}

RadialResidual radial_residual(std::span<const Eigen::Vector3d> points_uT,
                               const Eigen::Vector3d& hard_iron_uT,
                               const Eigen::Matrix3d& soft_iron, double field_uT) {
  RadialResidual r;
  if (points_uT.empty() || !(field_uT > 0.0)) return r;
  double ss = 0.0;
  double mx = 0.0;
  for (const auto& h : points_uT) {
    const double d = (soft_iron * (h - hard_iron_uT)).norm() - field_uT;
    ss += d * d;
    mx = std::max(mx, std::abs(d));
  }
  r.rms_uT = std::sqrt(ss / static_cast<double>(points_uT.size()));
  r.rms_percent = r.rms_uT / field_uT * 100.0;
  r.max_abs_percent = mx / field_uT * 100.0;
  return r;
}

double heading_coverage(std::span<const Eigen::Vector2d> vectors, int bins) {
  if (bins < 1) return 0.0;
  std::vector<bool> hit(static_cast<std::size_t>(bins), false);
  for (const auto& v : vectors) {
    if (!(v.norm() > 0.0)) continue;
    const double phi = std::atan2(v.y(), v.x());
    const int s = std::clamp(static_cast<int>(std::floor((phi + std::numbers::pi) / (2.0 * std::numbers::pi) * bins)),
                             0, bins - 1);
    hit[static_cast<std::size_t>(s)] = true;
  }
  return static_cast<double>(std::count(hit.begin(), hit.end(), true)) /
         static_cast<double>(bins);
}

}  // namespace bbx::calib
