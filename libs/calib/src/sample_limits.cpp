#include <bbx/calib/sample_limits.hpp>

#include <cmath>

#include <fmt/format.h>

#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>

namespace bbx::calib {

SampleLimits physical_sample_limits() {
  return {2.0 * *imu::accel_full_scale_g(3) * imu::standard_gravity_mps2,
          2.0 * *imu::gyro_full_scale_dps(3) * imu::rad_per_deg,
          2.0 * *imu::mag_max_abs_counts(16) * *imu::mag_uT_per_lsb(16) * 1.5};
}

std::optional<std::string> impossible_sample(const imu::ImuSample& s, bool with_mag) {
  if (!s.accel_mps2.allFinite() || !s.gyro_rads.allFinite() || (with_mag && !s.mag_uT.allFinite()) ||
      !std::isfinite(s.t_s))
    return std::string("non-finite value in");
  const SampleLimits l = physical_sample_limits();
  if (s.accel_mps2.cwiseAbs().maxCoeff() > l.accel_mps2 || s.gyro_rads.cwiseAbs().maxCoeff() > l.gyro_rads ||
      (with_mag && s.mag_uT.cwiseAbs().maxCoeff() > l.mag_uT))
    return fmt::format("physically impossible value (limits: |accel| {:.6g} m/s^2, |gyro| {:.6g} rad/s, "
                       "|mag| {:.6g} uT, twice the sensors' largest full scale) in",
                       l.accel_mps2, l.gyro_rads, l.mag_uT);
  return std::nullopt;
}

}  // namespace bbx::calib
