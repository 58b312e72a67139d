#pragma once
// The one place bbx::fusion builds and unpacks quaternions (docs/conventions.md "Quaternions"):
// Hamilton convention, scalar first in files and APIs. Eigen stores (x, y, z, w) internally, so
// never build an Eigen quaternion from a raw coefficient array; use these helpers.
#include <array>

#include <Eigen/Geometry>

namespace bbx::fusion {

/// Quaternion from scalar-first components w, x, y, z (no normalisation).
[[nodiscard]] inline Eigen::Quaterniond from_wxyz(double w, double x, double y, double z) {
  return Eigen::Quaterniond(w, x, y, z);  // Eigen's 4-scalar constructor is (w, x, y, z)
}
[[nodiscard]] inline Eigen::Quaterniond from_wxyz(const std::array<double, 4>& wxyz) {
  return from_wxyz(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
}
/// Components in file order w, x, y, z.
[[nodiscard]] inline std::array<double, 4> to_wxyz(const Eigen::Quaterniond& q) {
  return {q.w(), q.x(), q.y(), q.z()};
}

}  // namespace bbx::fusion
