// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the virtual sensors ask the outside world for: the register values a real MPU-9250 and
// AK8963 would latch at a sample instant, given the configuration their registers select.
// The rig's scenario adapter answers these from libs/sim; rig tests answer them from a table.
#include <array>
#include <cstdint>

namespace bbx::rig {

/// The MPU-9250 configuration the register file currently selects (register map rev 1.6).
struct MpuConfig {
  int accel_fs_code = 0;        ///< ACCEL_CONFIG[4:3]: +-2/4/8/16 g
  int gyro_fs_code = 0;         ///< GYRO_CONFIG[4:3]: +-250/500/1000/2000 dps
  int dlpf_cfg = 0;             ///< CONFIG[2:0] (gyro + temperature DLPF)
  int gyro_fchoice_b = 0;       ///< GYRO_CONFIG[1:0]
  int accel_dlpf_cfg = 0;       ///< ACCEL_CONFIG2[2:0]
  bool accel_fchoice_b = false; ///< ACCEL_CONFIG2[3]
  std::uint8_t accel_self_test_xyz = 0;  ///< ACCEL_CONFIG[7:5] as bits 2..0 = x,y,z
  std::uint8_t gyro_self_test_xyz = 0;   ///< GYRO_CONFIG[7:5] as bits 2..0 = x,y,z
  double sample_rate_hz = 0.0;  ///< data-ready rate these settings give
  /// The raw bytes of registers 0x19..0x1D (SMPLRT_DIV, CONFIG, GYRO_CONFIG, ACCEL_CONFIG,
  /// ACCEL_CONFIG2) the fields above were decoded from.
  std::array<std::uint8_t, 5> raw{};
};

/// One set of output registers ACCEL_XOUT..GYRO_ZOUT, in chip counts.
struct MpuReading {
  std::array<std::int16_t, 3> accel_raw{};
  std::int16_t temp_raw = 0;
  std::array<std::int16_t, 3> gyro_raw{};
};

/// AK8963 measurement settings (datasheet 8.3.6 CNTL1, 8.3.8 ASTC).
struct MagConfig {
  bool bits16 = false;     ///< CNTL1 BIT: 16-bit (0.15 uT/LSB) or 14-bit (0.6 uT/LSB)
  bool self_test = false;  ///< self-test mode with ASTC.SELF set: internal field applied
  std::uint8_t cntl1 = 0;  ///< raw CNTL1 (0x0A)
  std::uint8_t astc = 0;   ///< raw ASTC (0x0C)
};

/// One AK8963 measurement (HXL..HZH, unadjusted counts) and whether the sensor overflowed.
struct MagReading {
  std::array<std::int16_t, 3> h_raw{};
  bool overflow = false;  ///< ST2.HOFL: |X|+|Y|+|Z| >= 4912 uT (datasheet 6.4.3.6)
};

/// Source of the physical signals seen by the virtual chips.
class SensorSignals {
 public:
  virtual ~SensorSignals() = default;
  /// The firmware wrote a configuration register at t_s (times never decrease across all calls).
  virtual void mpu_config_written(double /*t_s*/, const MpuConfig& /*cfg*/) {}
  /// CNTL1 or ASTC written at t_s (a MODE write restarts the measurement timing).
  virtual void mag_config_written(double /*t_s*/, const MagConfig& /*cfg*/) {}
  /// Output registers latched at simulated time t_s under configuration cfg.
  virtual MpuReading mpu_sample(double t_s, const MpuConfig& cfg) = 0;
  /// Measurement completed at simulated time t_s.
  virtual MagReading mag_sample(double t_s, const MagConfig& cfg) = 0;
  /// Factory self-test codes: SELF_TEST_X/Y/Z_GYRO (0x00-0x02), SELF_TEST_X/Y/Z_ACCEL (0x0D-0x0F).
  [[nodiscard]] virtual std::array<std::uint8_t, 6> mpu_self_test_codes() const = 0;
  /// Fuse ROM ASAX, ASAY, ASAZ (0x10-0x12).
  [[nodiscard]] virtual std::array<std::uint8_t, 3> mag_asa() const = 0;
};

}  // namespace bbx::rig
