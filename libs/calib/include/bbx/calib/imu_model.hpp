#pragma once
// Applies a calibration to samples (the only code bbx-fuse needs from libs/calib). Estimation
// lives in the *_fit files; this file only evaluates the correction models of calibration.hpp.
#include <span>
#include <vector>

#include <bbx/calib/calibration.hpp>
#include <bbx/imu/sample.hpp>

namespace bbx::calib {

/// The correction models, precomputed from a Calibration. Sensors with calibrated == false
/// pass through unchanged (their parameters are the identity anyway).
class ImuModel {
 public:
  explicit ImuModel(const Calibration& c);
  [[nodiscard]] Eigen::Vector3d accel_mps2(const Eigen::Vector3d& raw_mps2) const;
  [[nodiscard]] Eigen::Vector3d gyro_rads(const Eigen::Vector3d& raw_rads) const;
  [[nodiscard]] Eigen::Vector3d mag_uT(const Eigen::Vector3d& raw_uT) const;
  /// The sample with its SI fields corrected; raw counts, index, time and flags unchanged.
  [[nodiscard]] imu::ImuSample apply(const imu::ImuSample& s) const;

 private:
  Eigen::Vector3d gyro_bias_rads_;
  Eigen::Vector3d accel_offset_mps2_;
  Eigen::Matrix3d accel_matrix_;
  Eigen::Vector3d mag_hard_iron_uT_;
  Eigen::Matrix3d mag_soft_iron_;
};

[[nodiscard]] std::vector<imu::ImuSample> apply_calibration(
    const Calibration& c, std::span<const imu::ImuSample> samples);

}  // namespace bbx::calib
