#include <bbx/sim/device_errors.hpp>

#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>

namespace bbx::sim {

using bbx::imu::rad_per_deg;
using bbx::imu::standard_gravity_mps2;

Eigen::Vector3d GyroErrors::default_bias_rads() {
  // thesis 4.1: mean of 1000 static samples at +-250 dps (131 LSB/dps).
  return Eigen::Vector3d(66.583, 66.710, 44.185) / *bbx::imu::gyro_lsb_per_dps(0) * rad_per_deg;
}

Eigen::Matrix3d GyroErrors::default_scale_misalignment() {
  Eigen::Matrix3d m;
  m << 1.006, 0.004, -0.003,
       -0.002, 0.995, 0.005,
       0.003, -0.004, 1.008;
  return m;
}

Eigen::Vector3d AccelErrors::default_offset_mps2() {
  // thesis 4.3 (least squares), counts at +-2 g (16384 LSB/g).
  return Eigen::Vector3d(178.883319, 313.812427, 2184.195236) / *bbx::imu::accel_lsb_per_g(0) *
         standard_gravity_mps2;
}

Eigen::Matrix3d AccelErrors::default_scale_misalignment() {
  Eigen::Matrix3d m;
  m << 1.004, 0.003, -0.002,
       0.0, 0.997, 0.004,
       0.0, 0.0, 1.006;  // upper-triangular: the accel frame defines the axes (common convention)
  return m;
}

Eigen::Vector3d MagErrors::default_hard_iron_uT() {
  // thesis 4.4, counts of 0.15 uT (16-bit output).
  return Eigen::Vector3d(97.1367187, 114.296875, -255.820312) * *bbx::imu::mag_uT_per_lsb(16);
}

Eigen::Matrix3d MagErrors::default_soft_iron() {
  // W = inverse of the thesis's diagonal correction (thesis 4.4), plus symmetric cross terms.
  Eigen::Matrix3d w;
  w << 1.0 / 1.0421361643, 0.020, -0.015,
       0.020, 1.0 / 0.9165464165, 0.010,
       -0.015, 0.010, 1.0 / 1.0533187009;
  return w;
}

DeviceErrors DeviceErrors::ideal() {
  DeviceErrors e;
  e.gyro.bias_rads.setZero();
  e.gyro.scale_misalignment.setIdentity();
  e.gyro.noise_density_dps_rthz = 0.0;
  e.gyro.bias_random_walk_dps_rts = 0.0;
  e.accel.offset_mps2.setZero();
  e.accel.scale_misalignment.setIdentity();
  e.accel.noise_density_g_rthz = 0.0;
  e.accel.offset_random_walk_mps2_rts = 0.0;
  e.mag.hard_iron_uT.setZero();
  e.mag.soft_iron.setIdentity();
  e.mag.asa = {128, 128, 128};
  e.mag.noise_uT = 0.0;
  return e;
}

DeviceErrors DeviceErrors::without_noise() const {
  DeviceErrors e = *this;
  e.gyro.noise_density_dps_rthz = 0.0;
  e.gyro.bias_random_walk_dps_rts = 0.0;
  e.accel.noise_density_g_rthz = 0.0;
  e.accel.offset_random_walk_mps2_rts = 0.0;
  e.mag.noise_uT = 0.0;
  return e;
}

}  // namespace bbx::sim
