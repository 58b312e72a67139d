#pragma once
// The one raw -> SI conversion of an MPU-9250 + AK8963 record (datasheet scales, uncalibrated) and
// the one rule for the flags a record's values imply. Parser, simulator and CSV reader all call it.
//
//   const bbx::imu::Scales k = bbx::imu::scales_from_codes({.accel_fs_code = 2, ...});
//   bbx::imu::decode(sample, k);               // dump format 1: no ST1/ST2 in the record
//   bbx::imu::decode(sample, k, MagStatus{st1, st2});  // the chip's status bytes are known
//
// Magnetometer overflow (docs/conventions.md, "Decoding raw counts"): flag_mag_overflow is set when
// the chip's own flag ST2.HOFL is set (AK8963 datasheet 8.3.5; only when the record carries ST2) or
// when an axis lies outside the data range the chip can output, |h| > 32760 (16-bit) or > 8190
// (14-bit) (datasheet 8.3.4): such a value is not a measurement (the firmware records -32768 for an
// overflowed or unread magnetometer).
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include <bbx/imu/sample.hpp>
#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>

namespace bbx::imu {

/// Full-scale codes as a dump header (or a CSV's parameters) declares them; nullopt = unknown.
struct ScaleCodes {
  std::optional<int> accel_fs_code;       ///< ACCEL_FS_SEL 0..3
  std::optional<int> gyro_fs_code;        ///< GYRO_FS_SEL 0..3
  std::optional<int> mag_output_bits;     ///< 14 or 16 (CNTL1 BIT)
  std::array<std::optional<std::uint8_t>, 3> mag_asa;  ///< fuse-ROM ASA bytes x, y, z
};

/// Per-axis factors raw -> SI. NaN where a code is unknown or invalid, so the affected SI values
/// come out NaN while the raw counts stay (docs/dump-format.md 6.2).
struct Scales {
  double accel_mps2_per_lsb = std::numeric_limits<double>::quiet_NaN();
  double gyro_rads_per_lsb = std::numeric_limits<double>::quiet_NaN();
  std::array<double, 3> mag_uT_per_lsb{std::numeric_limits<double>::quiet_NaN(),
                                       std::numeric_limits<double>::quiet_NaN(),
                                       std::numeric_limits<double>::quiet_NaN()};  ///< ASA applied
  /// Largest |h| that is a measurement; 32768 (no range check) when the output bits are unknown.
  int mag_max_abs_counts = 32768;
};

[[nodiscard]] constexpr Scales scales_from_codes(const ScaleCodes& c) {
  Scales k;
  if (c.accel_fs_code) {
    if (const auto lsb = accel_lsb_per_g(*c.accel_fs_code)) {
      k.accel_mps2_per_lsb = standard_gravity_mps2 / *lsb;
    }
  }
  if (c.gyro_fs_code) {
    if (const auto lsb = gyro_lsb_per_dps(*c.gyro_fs_code)) {
      k.gyro_rads_per_lsb = rad_per_deg / *lsb;
    }
  }
  if (c.mag_output_bits) {
    const auto res = mag_uT_per_lsb(*c.mag_output_bits);
    const auto lim = mag_max_abs_counts(*c.mag_output_bits);
    if (res && lim) {
      k.mag_max_abs_counts = *lim;
      for (std::size_t a = 0; a < 3; ++a) {
        if (c.mag_asa[a]) k.mag_uT_per_lsb[a] = mag_asa_factor(*c.mag_asa[a]) * *res;
      }
    }
  }
  return k;
}

/// AK8963 status bytes read with a measurement (datasheet 8.3.3 ST1, 8.3.5 ST2).
struct MagStatus {
  std::uint8_t st1 = 0x01;  ///< bit 0 DRDY, bit 1 DOR
  std::uint8_t st2 = 0x10;  ///< bit 3 HOFL, bit 4 BITM
  static constexpr std::uint8_t st1_drdy = 0x01;
  static constexpr std::uint8_t st2_hofl = 0x08;
};

/// Fills sample.accel_mps2 / gyro_rads / mag_uT from sample.*_raw and ORs the decoder flags
/// (saturation, mag overflow, mag not ready) into sample.flags; other fields are left as they are.
/// `status`: the record's ST1/ST2 if it carries them (dump format 1 does not).
inline void decode(ImuSample& sample, const Scales& k,
                      const std::optional<MagStatus>& status = std::nullopt) {
  std::uint32_t flags = 0;
  for (std::size_t a = 0; a < 3; ++a) {
    const std::int16_t ar = sample.accel_raw.xyz[a];
    const std::int16_t gr = sample.gyro_raw.xyz[a];
    const std::int16_t hr = sample.mag_raw.xyz[a];
    const auto i = static_cast<Eigen::Index>(a);
    sample.accel_mps2[i] = ar * k.accel_mps2_per_lsb;
    sample.gyro_rads[i] = gr * k.gyro_rads_per_lsb;
    sample.mag_uT[i] = hr * k.mag_uT_per_lsb[a];
    // An int16 limit is where the ADC clips (MPU-9250 full scale): the true value may be beyond.
    if (ar == -32768 || ar == 32767) flags |= flag_accel_saturated;
    if (gr == -32768 || gr == 32767) flags |= flag_gyro_saturated;
    if ((hr < 0 ? -static_cast<int>(hr) : static_cast<int>(hr)) > k.mag_max_abs_counts) {
      flags |= flag_mag_overflow;
    }
  }
  if (status) {
    if ((status->st2 & MagStatus::st2_hofl) != 0) flags |= flag_mag_overflow;
    if ((status->st1 & MagStatus::st1_drdy) == 0) flags |= flag_mag_not_ready;
  }
  sample.flags |= flags;
}

}  // namespace bbx::imu
