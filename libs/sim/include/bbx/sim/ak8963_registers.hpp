#pragma once
// AK8963 register-level interface (AK8963 datasheet MS1356-E-02, section 8.3): modes, data and
// status registers, fuse ROM.
#include <array>
#include <cstdint>

namespace bbx::sim {

/// Registers the firmware writes that change the output.
struct MagConfig {
  std::uint8_t cntl1 = 0x16;  ///< 0x0A CNTL1: BIT (bit 4: 1 = 16-bit), MODE 3:0 (0x6 = continuous 2)
  std::uint8_t astc = 0x00;   ///< 0x0C ASTC: SELF bit 6 (internal field for self-test)

  [[nodiscard]] int mode() const { return cntl1 & 0x0F; }
  [[nodiscard]] int output_bits() const { return (cntl1 & 0x10) != 0 ? 16 : 14; }
  [[nodiscard]] bool self_field() const { return (astc & 0x40) != 0; }
  friend bool operator==(const MagConfig&, const MagConfig&) = default;
};

/// CNTL1 MODE values (datasheet 8.3.6).
enum class MagMode : int {
  power_down = 0x0,
  single = 0x1,
  continuous_1 = 0x2,  ///< 8 Hz
  continuous_2 = 0x6,  ///< 100 Hz
  external_trigger = 0x4,
  self_test = 0x8,
  fuse_rom = 0xF,
};

/// The data/status registers 0x02..0x09 as values.
struct MagOutput {
  std::array<std::int16_t, 3> h_raw{};  ///< HX, HY, HZ in the AK8963 frame (before ASA)
  bool drdy = false;   ///< ST1 bit 0: a measurement not yet read (cleared by mag_data_read())
  bool dor = false;    ///< ST1 bit 1: at least one measurement was skipped (overwritten unread)
  bool hofl = false;   ///< ST2 bit 3: magnetic sensor overflow (|sum| beyond 4912 uT)
  bool bitm = true;    ///< ST2 bit 4: mirror of CNTL1 BIT (16-bit output)
  std::uint64_t measurement = 0;  ///< number of measurements completed so far (0 = none yet)
  double t_measured_s = 0.0;      ///< when the data in h_raw was measured
  std::uint8_t cntl1_now = 0;     ///< CNTL1 as the chip holds it now (single/self-test return to 0)

  [[nodiscard]] std::uint8_t st1() const;
  [[nodiscard]] std::uint8_t st2() const;
  /// The 8 bytes 0x02..0x09: ST1, HXL, HXH, HYL, HYH, HZL, HZH, ST2 (little-endian data).
  [[nodiscard]] std::array<std::uint8_t, 8> registers() const;
};

/// Measurement period of continuous modes (datasheet 6.4.3.2: mode 1 8 Hz, mode 2 100 Hz).
inline constexpr double mag_continuous_1_period_s = 0.125;
inline constexpr double mag_continuous_2_period_s = 0.010;
/// Single-measurement / self-test conversion time used by the model (datasheet tSM typ. 7.2 ms).
inline constexpr double mag_conversion_s = 0.0072;

}  // namespace bbx::sim
