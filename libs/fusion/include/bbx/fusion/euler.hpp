#pragma once
// Euler angles exactly as the thesis reports them (Appendix A): quatern2euler(quaternConj(q)) of
// the x-io MATLAB quaternion library, in degrees. That is the aerospace Z-Y-X sequence of the
// rotation matrix R of q = nwu_from_f (docs/conventions.md "Euler angles"):
//   nwu_from_f = Rz(yaw) * Ry(pitch) * Rx(roll)   (thesis 2.26 matrices)
//   roll  = atan2(R32, R33), pitch = -atan(R31 / sqrt(1 - R31^2)), yaw = atan2(R21, R11).
// Ranges: roll, yaw in [-180, 180]; pitch in [-90, 90]. At pitch +-90 deg (gimbal lock,
// thesis 2.28) roll and yaw are not unique: use the quaternion.
#include <Eigen/Geometry>

namespace bbx::fusion {

struct EulerZyxDeg {
  double roll_deg = 0.0;   ///< about x (phi)
  double pitch_deg = 0.0;  ///< about y (theta)
  double yaw_deg = 0.0;    ///< about z (psi); nwu z is up, so yaw grows towards west
  friend bool operator==(const EulerZyxDeg&, const EulerZyxDeg&) = default;
};

/// Roll, pitch, yaw of `nwu_from_f` (expects a unit quaternion). Identical to the x-io formula
/// except that R31 is clamped to [-1, 1], where rounding would make MATLAB's result complex.
[[nodiscard]] EulerZyxDeg euler_zyx_deg(const Eigen::Quaterniond& nwu_from_f);

/// Inverse of euler_zyx_deg: Rz(yaw) * Ry(pitch) * Rx(roll) as a unit quaternion with w >= 0.
[[nodiscard]] Eigen::Quaterniond quaternion_from_euler_zyx_deg(const EulerZyxDeg& angles);

}  // namespace bbx::fusion
