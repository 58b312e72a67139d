#include <bbx/fusion/euler.hpp>

#include <algorithm>
#include <cmath>

#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>

namespace bbx::fusion {

EulerZyxDeg euler_zyx_deg(const Eigen::Quaterniond& q) {
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  // Elements of R(nwu_from_f) (the quaternion rotation matrix, thesis 2.39); x-io builds them from
  // quaternConj(q) in transposed form, which is
  // the same matrix.
  const double r11 = 2.0 * w * w - 1.0 + 2.0 * x * x;
  const double r21 = 2.0 * (x * y + w * z);
  const double r31 = std::clamp(2.0 * (x * z - w * y), -1.0, 1.0);
  const double r32 = 2.0 * (y * z + w * x);
  const double r33 = 2.0 * w * w - 1.0 + 2.0 * z * z;
  constexpr double deg_per_rad = 1.0 / imu::rad_per_deg;
  return {std::atan2(r32, r33) * deg_per_rad,
          -std::atan(r31 / std::sqrt(1.0 - r31 * r31)) * deg_per_rad,
          std::atan2(r21, r11) * deg_per_rad};
}

Eigen::Quaterniond quaternion_from_euler_zyx_deg(const EulerZyxDeg& e) {
  const Eigen::Quaterniond q =
      Eigen::AngleAxisd(e.yaw_deg * imu::rad_per_deg, Eigen::Vector3d::UnitZ()) *
      Eigen::AngleAxisd(e.pitch_deg * imu::rad_per_deg, Eigen::Vector3d::UnitY()) *
      Eigen::AngleAxisd(e.roll_deg * imu::rad_per_deg, Eigen::Vector3d::UnitX());
  return q.w() < 0.0 ? Eigen::Quaterniond(-q.w(), -q.x(), -q.y(), -q.z()) : q;
}

}  // namespace bbx::fusion
