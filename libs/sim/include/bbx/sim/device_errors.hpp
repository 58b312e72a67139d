#pragma once
// The true error set of one simulated device. Defaults: the thesis's measured results (DIGEST.md
// "Calibration", thesis section 4.2) where it measured them, datasheet-typical values elsewhere;
// docs/scenarios.md "Device errors" lists the source of each default.
//
// Sensor models (all vectors in the sensor's own frame, docs/conventions.md):
//   gyro  : w_meas  = gyro.scale_misalignment  * w_true + gyro.bias_rads (+ random walk)  + noise
//   accel : f_meas  = accel.scale_misalignment * f_true + accel.offset_mps2 (+ random walk) + noise
//   mag   : h_meas  = mag.soft_iron * h_true_mag + mag.hard_iron_uT + noise      (thesis 2.20)
//           raw     = round(h_meas / (uT_per_lsb * asa_factor(asa)))
//                     (so that thesis 2.9 recovers h_meas)
#include <array>
#include <cstdint>

#include <Eigen/Core>

#include <bbx/sim/mpu_registers.hpp>

namespace bbx::sim {

struct GyroErrors {
  /// Constant bias. Default: thesis 4.1, (66.583, 66.710, 44.185) counts at +-250 dps / 131.
  Eigen::Vector3d bias_rads = default_bias_rads();
  /// Scale factor and cross-axis matrix (identity = perfect). Default: small values inside the
  /// datasheet's +-3 % sensitivity tolerance and +-2 % cross-axis sensitivity.
  Eigen::Matrix3d scale_misalignment = default_scale_misalignment();
  /// White rate noise density (MPU-9250 product spec. Table 1: 0.01 dps/sqrt(Hz)).
  double noise_density_dps_rthz = 0.01;
  /// Bias random walk (rate random walk), dps per sqrt(s). Not in the datasheet; assumption.
  double bias_random_walk_dps_rts = 0.0005;
  /// Bias temperature coefficient, dps per degC (datasheet: up to +-30 dps over -40..85 degC).
  Eigen::Vector3d bias_tempco_dps_per_degC = Eigen::Vector3d::Zero();
  /// Multiplier of the self-test response per axis: 1 healthy; < 0.5 fails thesis Table 2.1.
  Eigen::Vector3d self_test_gain = Eigen::Vector3d::Ones();

  static Eigen::Vector3d default_bias_rads();
  static Eigen::Matrix3d default_scale_misalignment();
};

struct AccelErrors {
  /// Constant offset. Default: thesis 4.3 (least squares), (178.88, 313.81, 2184.20) counts at
  /// +-2 g (1/16384 g per count) times 9.80665 m/s^2.
  Eigen::Vector3d offset_mps2 = default_offset_mps2();
  /// Scale factor and cross-axis matrix. Default: small values inside the datasheet tolerances
  /// (+-3 % sensitivity, +-2 % cross axis); the thesis's scale 0.000061 = 1/16384 carries no
  /// resolvable scale error.
  Eigen::Matrix3d scale_misalignment = default_scale_misalignment();
  /// White noise density (product spec. Table 2: 300 ug/sqrt(Hz)), in g per sqrt(Hz).
  double noise_density_g_rthz = 300e-6;
  /// Offset random walk, m/s^2 per sqrt(s). Assumption (not in the datasheet).
  double offset_random_walk_mps2_rts = 2e-5;
  /// Offset temperature coefficient, m/s^2 per degC (datasheet +-1.5 mg/degC x/y).
  Eigen::Vector3d offset_tempco_mps2_per_degC = Eigen::Vector3d::Zero();
  /// Multiplier of the self-test response per axis: 1 healthy; outside 0.5..1.5 fails Table 2.1.
  Eigen::Vector3d self_test_gain = Eigen::Vector3d::Ones();

  static Eigen::Vector3d default_offset_mps2();
  static Eigen::Matrix3d default_scale_misalignment();
};

struct MagErrors {
  /// Hard iron V in the AK8963 frame. Default: thesis 4.4, (97.137, 114.297, -255.820)
  /// counts x 0.15 uT.
  Eigen::Vector3d hard_iron_uT = default_hard_iron_uT();
  /// Soft iron W (full 3x3) in the AK8963 frame. Default: the inverse of the thesis's correction
  /// diag(1.0421, 0.9165, 1.0533) (thesis 4.4) plus small symmetric off-diagonal terms.
  Eigen::Matrix3d soft_iron = default_soft_iron();
  /// Fuse-ROM sensitivity adjustment bytes ASAX/Y/Z (thesis self-test printout: 179 180 167).
  std::array<std::uint8_t, 3> asa{179, 180, 167};
  /// White noise, uT rms per measurement and axis (assumption: ~2 LSB at 16-bit).
  double noise_uT = 0.3;
  /// Internal self-test field in adjusted 16-bit counts (after ASA), datasheet-healthy default
  /// (inside Table 2.2: |hx|,|hy| <= 200, -3200 <= hz <= -800). Set outside to make it fail.
  Eigen::Vector3d self_test_field_lsb16 = Eigen::Vector3d(12.0, -18.0, -1350.0);

  static Eigen::Vector3d default_hard_iron_uT();
  static Eigen::Matrix3d default_soft_iron();
};

struct DeviceErrors {
  GyroErrors gyro;
  AccelErrors accel;
  MagErrors mag;
  /// Factory self-test codes (OTP). Default: codes whose thesis 2.8 response stays inside +-2 g /
  /// +-250 dps with gravity and bias added.
  MpuFactoryCodes factory_codes{{0xA8, 0xAC, 0xB0}, {0x66, 0x68, 0x70}};
  /// Die temperature: start value and first-order warm-up (T = T0 + dT (1 - exp(-t/tau))).
  double temp_start_degC = 25.0;
  double temp_warmup_delta_degC = 0.0;
  double temp_warmup_tau_s = 300.0;

  /// A perfect device: no bias, identity matrices, zero noise/random walk, ASA = 128, no hard or
  /// soft iron. Self-test codes and fields are kept (they are not errors).
  [[nodiscard]] static DeviceErrors ideal();
  /// The same errors with every noise and random-walk term set to zero.
  [[nodiscard]] DeviceErrors without_noise() const;
};

}  // namespace bbx::sim
