#include <bbx/calib/imu_model.hpp>

namespace bbx::calib {

ImuModel::ImuModel(const Calibration& c)
    : gyro_bias_rads_(c.gyro.bias_rads),
      accel_offset_mps2_(c.accel.offset_mps2),
      accel_matrix_(c.accel.matrix),
      mag_hard_iron_uT_(c.mag.hard_iron_uT),
      mag_soft_iron_(c.mag.soft_iron) {}

// thesis 2.11 with a full matrix in place of the diagonal scale m_a.
Eigen::Vector3d ImuModel::accel_mps2(const Eigen::Vector3d& raw_mps2) const {
  return accel_matrix_ * (raw_mps2 - accel_offset_mps2_);
}

Eigen::Vector3d ImuModel::gyro_rads(const Eigen::Vector3d& raw_rads) const {
  return raw_rads - gyro_bias_rads_;
}

// thesis 2.21: W^-1 (y - V), soft_iron = W^-1, hard_iron = V.
Eigen::Vector3d ImuModel::mag_uT(const Eigen::Vector3d& raw_uT) const {
  return mag_soft_iron_ * (raw_uT - mag_hard_iron_uT_);
}

imu::ImuSample ImuModel::apply(const imu::ImuSample& s) const {
  imu::ImuSample out = s;
  out.accel_mps2 = accel_mps2(s.accel_mps2);
  out.gyro_rads = gyro_rads(s.gyro_rads);
  out.mag_uT = mag_uT(s.mag_uT);
  return out;
}

std::vector<imu::ImuSample> apply_calibration(const Calibration& c,
                                                std::span<const imu::ImuSample> samples) {
  const ImuModel model(c);
  std::vector<imu::ImuSample> out;
  out.reserve(samples.size());
  for (const auto& s : samples) out.push_back(model.apply(s));
  return out;
}

}  // namespace bbx::calib
