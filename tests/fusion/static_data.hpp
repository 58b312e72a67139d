#pragma once
// Test helper: a device at rest in a known orientation (truth nwu_from_f), sensors already in
// frame F (use Alignment::none()), calibrated (no bias), with seeded white noise.
#include <random>
#include <vector>

#include <bbx/imu/sample.hpp>
#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>
#include <Eigen/Geometry>

namespace bbx::fusion::test {

struct StaticNoise {
  double accel_mps2 = 0.05;
  double gyro_rads = 0.002;
  double mag_uT = 0.3;
};

/// Earth field in nwu: 18 uT horizontal north, 14 uT down (dip about 38 deg).
inline const Eigen::Vector3d field_in_nwu_uT{18.0, 0.0, -14.0};

inline std::vector<imu::ImuSample> static_samples(const Eigen::Quaterniond& nwu_from_f,
                                                    double duration_s, double rate_hz,
                                                    unsigned seed, StaticNoise noise = {}) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  const Eigen::Matrix3d f_from_nwu = nwu_from_f.toRotationMatrix().transpose();
  const Eigen::Vector3d f = f_from_nwu * Eigen::Vector3d(0, 0, imu::standard_gravity_mps2);
  const Eigen::Vector3d h = f_from_nwu * field_in_nwu_uT;
  const auto count = static_cast<std::size_t>(duration_s * rate_hz + 0.5);
  std::vector<imu::ImuSample> out(count);
  for (std::size_t k = 0; k < count; ++k) {
    auto& s = out[k];
    s.index = static_cast<std::uint32_t>(k);
    s.t_s = static_cast<double>(k) / rate_hz;
    for (int i = 0; i < 3; ++i) {
      s.accel_mps2[i] = f[i] + noise.accel_mps2 * n01(rng);
      s.gyro_rads[i] = noise.gyro_rads * n01(rng);
      s.mag_uT[i] = h[i] + noise.mag_uT * n01(rng);
    }
  }
  return out;
}

}  // namespace bbx::fusion::test
