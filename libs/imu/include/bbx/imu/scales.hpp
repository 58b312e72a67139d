#pragma once
// Datasheet scale tables of the MPU-9250 / AK8963 (uncalibrated): full-scale codes -> LSB per
// unit, the AK8963 data range and the ASA sensitivity adjustment. decode.hpp turns them into the
// one raw -> SI conversion; the simulator quantises with the same tables.
// Sources: MPU-9250 Product Specification rev 1.1, Tables 1-2 (sensitivity scale factors);
// AK8963 datasheet, sections 8.3.4 (data range) and 8.3.11 (ASA, thesis 2.9).
#include <cstdint>
#include <optional>

namespace bbx::imu {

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
/// Largest magnitude the AK8963 data registers hold for a measurement (datasheet 8.3.4: 16-bit
/// -32760..32760, 14-bit -8190..8190). A value beyond it is not a measurement (decode.hpp).
[[nodiscard]] constexpr std::optional<int> mag_max_abs_counts(int output_bits) {
  if (output_bits == 16) return 32760;
  if (output_bits == 14) return 8190;
  return std::nullopt;
}

/// Sensitivity adjustment from the fuse-ROM ASA byte (AK8963 datasheet 8.3.11, thesis 2.9):
/// H_adj = H * ((ASA - 128) * 0.5 / 128 + 1).
[[nodiscard]] constexpr double mag_asa_factor(std::uint8_t asa) {
  return (static_cast<double>(asa) - 128.0) * 0.5 / 128.0 + 1.0;
}

}  // namespace bbx::imu
