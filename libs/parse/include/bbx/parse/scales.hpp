#pragma once
// Datasheet scale factors of the MPU-9250 / AK8963, the only conversion from raw counts to SI the
// parser applies (uncalibrated). Shared by parse (decode), sim (quantise) and calib (raw CSV input).
// Sources: MPU-9250 Product Specification rev 1.1, Tables 1-2 (sensitivity scale factors);
// AK8963 datasheet, section 8.3.11 and eq. for ASA (thesis eq. 2.9).
#include <cstdint>
#include <optional>

namespace bbx::parse {

inline constexpr double standard_gravity_mps2 = 9.80665;  // CGPM 1901, thesis G_PADRAO
inline constexpr double pi = 3.14159265358979323846;
inline constexpr double rad_per_deg = pi / 180.0;

/// ACCEL_FS_SEL code 0..3 (+-2/4/8/16 g). LSB per g: 16384 / 2^code.
[[nodiscard]] constexpr std::optional<double> accel_lsb_per_g(int fs_code) {
  if (fs_code < 0 || fs_code > 3) return std::nullopt;
  return 16384.0 / static_cast<double>(1 << fs_code);
}

/// GYRO_FS_SEL code 0..3 (+-250/500/1000/2000 dps). LSB per dps as printed in the datasheet
/// (131, 65.5, 32.8, 16.4): the datasheet rounds the last two, and we follow the datasheet.
[[nodiscard]] constexpr std::optional<double> gyro_lsb_per_dps(int fs_code) {
  switch (fs_code) {
    case 0: return 131.0;
    case 1: return 65.5;
    case 2: return 32.8;
    case 3: return 16.4;
    default: return std::nullopt;
  }
}

/// Full-scale range in g / dps for a code (for saturation checks and docs).
[[nodiscard]] constexpr std::optional<double> accel_full_scale_g(int fs_code) {
  if (fs_code < 0 || fs_code > 3) return std::nullopt;
  return 2.0 * static_cast<double>(1 << fs_code);
}
[[nodiscard]] constexpr std::optional<double> gyro_full_scale_dps(int fs_code) {
  if (fs_code < 0 || fs_code > 3) return std::nullopt;
  return 250.0 * static_cast<double>(1 << fs_code);
}

/// AK8963 output bit setting (CNTL1 BIT): 16-bit -> 0.15 uT/LSB, 14-bit -> 0.6 uT/LSB.
[[nodiscard]] constexpr std::optional<double> mag_uT_per_lsb(int output_bits) {
  if (output_bits == 16) return 0.15;
  if (output_bits == 14) return 0.6;
  return std::nullopt;
}
/// Largest magnitude of a valid AK8963 reading per axis (datasheet 8.3.5: 16-bit -32760..32760,
/// 14-bit -8190..8190); beyond it the chip sets HOFL.
[[nodiscard]] constexpr std::optional<int> mag_max_abs_counts(int output_bits) {
  if (output_bits == 16) return 32760;
  if (output_bits == 14) return 8190;
  return std::nullopt;
}

/// Sensitivity adjustment from the fuse-ROM ASA byte (AK8963 datasheet 8.3.11, thesis eq. 2.9):
/// H_adj = H * ((ASA - 128) * 0.5 / 128 + 1).
[[nodiscard]] constexpr double mag_asa_factor(std::uint8_t asa) {
  return (static_cast<double>(asa) - 128.0) * 0.5 / 128.0 + 1.0;
}

}  // namespace bbx::parse
