#pragma once
// The physical limits of a sample (issue 9: an absurd finite input is rejected with its line, never
// integrated into NaN): twice the largest full scale of each sensor, MPU-9250 +-16 g / +-2000 dps,
// AK8963 32760 counts x 0.15 uT x the largest ASA factor 1.5. No calibration can make a reading
// beyond this physically possible, so it is a corrupted or fabricated input, not a hard manoeuvre.
// Used by every reader of SI samples that did not decode them from raw counts (bbx-fuse's fusion,
// bbx-calib's CSV input).
#include <optional>
#include <string>

#include <bbx/imu/sample.hpp>

namespace bbx::calib {

struct SampleLimits {
  double accel_mps2;
  double gyro_rads;
  double mag_uT;
};
[[nodiscard]] SampleLimits physical_sample_limits();

/// Why `s` is impossible (non-finite or beyond the limits; the magnetometer only if `with_mag`),
/// naming the limits and ending in "in", for the caller to name the sample; nullopt if possible.
[[nodiscard]] std::optional<std::string> impossible_sample(const imu::ImuSample& s, bool with_mag);

}  // namespace bbx::calib
