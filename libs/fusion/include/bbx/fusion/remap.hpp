#pragma once
// Axis alignment: the one place where sensor axes are remapped before fusion
// (docs/conventions.md "Sensor frames" and "Alignment used by the thesis").
// Input frames: accel/gyro in the MPU frame `mpu`, magnetometer in the AK8963 frame `mag`.
// Output frame F: the sensor frame Madgwick's filter sees.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace bbx::fusion {

/// AK8963 axes in MPU coordinates (MPU-9250 product specification, axis figure):
/// x_mag = y_mpu, y_mag = x_mpu, z_mag = -z_mpu.
[[nodiscard]] Eigen::Matrix3d mpu_from_mag();

struct Alignment {
  Eigen::Matrix3d f_from_mpu = Eigen::Matrix3d::Identity();  ///< applied to accel and gyro
  Eigen::Matrix3d f_from_mag = Eigen::Matrix3d::Identity();  ///< applied to the magnetometer

  /// Thesis section 4.3.1: ax'=-ax, ay'=-ay, gx'=-gx, gy'=-gy, hx'=-hy, hy'=-hx, hz'=-hz,
  /// i.e. F = MPU rotated 180 deg about z_mpu, mag brought in through mpu_from_mag().
  [[nodiscard]] static Alignment seed();
  /// Input already in F for all three sensors (both matrices identity).
  [[nodiscard]] static Alignment none();
  /// General proper rotation f_from_mpu; the magnetometer follows through mpu_from_mag(), so
  /// the input is expected in the dump's per-sensor frames (like `seed`, unlike `none`).
  [[nodiscard]] static Alignment from_f_from_mpu(const Eigen::Matrix3d& f_from_mpu);

  /// Reasons the alignment is unusable (empty = valid): each matrix must be a proper rotation
  /// (orthonormal to 1e-6, determinant +1), otherwise F would not be a right-handed frame.
  [[nodiscard]] std::vector<std::string> validate() const;
};

}  // namespace bbx::fusion
