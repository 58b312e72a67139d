#pragma once
// Internal rotation helpers (one place for the math; docs/conventions.md).
#include <algorithm>
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace bbx::sim::detail {

inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

/// SO(3) exponential of a rotation vector.
inline Eigen::Quaterniond exp_map(const Eigen::Vector3d& r) {
  const double angle = r.norm();
  if (angle < 1e-300) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, r / angle));
}

/// Right Jacobian of SO(3): for R(t) = R0 Exp(r(t)), body rate w = Jr(r) r'.
inline Eigen::Matrix3d right_jacobian(const Eigen::Vector3d& r) {
  const double th = r.norm();
  const Eigen::Matrix3d k = skew(r);
  double c1 = 0.0;
  double c2 = 0.0;
  if (th < 1e-4) {  // series: (1-cos)/th^2 = 1/2 - th^2/24, (th - sin)/th^3 = 1/6 - th^2/120
    c1 = 0.5 - th * th / 24.0;
    c2 = 1.0 / 6.0 - th * th / 120.0;
  } else {
    c1 = (1.0 - std::cos(th)) / (th * th);
    c2 = (th - std::sin(th)) / (th * th * th);
  }
  return Eigen::Matrix3d::Identity() - c1 * k + c2 * k * k;
}

inline Eigen::Matrix3d rot_x(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix(); }
inline Eigen::Matrix3d rot_y(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix(); }
inline Eigen::Matrix3d rot_z(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

/// ned_from_body of ZYX Euler angles (heading psi, pitch theta, roll phi), radians.
inline Eigen::Matrix3d from_euler_zyx(double psi, double theta, double phi) {
  return rot_z(psi) * rot_y(theta) * rot_x(phi);
}

/// ZYX Euler angles (psi, theta, phi) of a rotation matrix (docs/conventions.md formulas).
inline Eigen::Vector3d euler_zyx(const Eigen::Matrix3d& r) {
  const double s = std::clamp(-r(2, 0), -1.0, 1.0);
  return {std::atan2(r(1, 0), r(0, 0)), std::asin(s), std::atan2(r(2, 1), r(2, 2))};
}

/// Quaternion from a rotation matrix, sign fixed to w >= 0 for deterministic output.
inline Eigen::Quaterniond to_quat(const Eigen::Matrix3d& r) {
  Eigen::Quaterniond q(r);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  return q;
}

/// AK8963 axes from MPU axes: x_mag = y_mpu, y_mag = x_mpu, z_mag = -z_mpu (docs/conventions.md).
inline Eigen::Matrix3d mag_from_mpu() {
  Eigen::Matrix3d m;
  m << 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, -1.0;
  return m;
}

}  // namespace bbx::sim::detail
