#pragma once
// MPU-9250 register-level interface of the simulator: the configuration registers the firmware
// writes and the output registers it reads at a data-ready tick (register map RM-MPU-9250A-00).
#include <array>
#include <cstdint>

namespace bbx::sim {

/// The configuration registers that change what the MPU outputs. Raw bytes exactly as written by
/// the firmware; the accessors decode the fields.
struct MpuConfig {
  std::uint8_t smplrt_div = 9;        ///< 0x19 SMPLRT_DIV: rate = 1 kHz / (1 + div) (DLPF 1..6)
  std::uint8_t config = 0x03;         ///< 0x1A CONFIG: DLPF_CFG = bits 2:0
  std::uint8_t gyro_config = 0x18;    ///< 0x1B: XG/YG/ZG_ST bits 7:5, GYRO_FS_SEL 4:3, FCHOICE_B 1:0
  std::uint8_t accel_config = 0x10;   ///< 0x1C: AX/AY/AZ_ST_EN bits 7:5, ACCEL_FS_SEL 4:3
  std::uint8_t accel_config2 = 0x03;  ///< 0x1D: ACCEL_FCHOICE_B bit 3, A_DLPF_CFG 2:0

  [[nodiscard]] int dlpf_code() const { return config & 0x07; }
  [[nodiscard]] int accel_dlpf_code() const { return accel_config2 & 0x07; }
  [[nodiscard]] int gyro_fs_code() const { return (gyro_config >> 3) & 0x03; }
  [[nodiscard]] int accel_fs_code() const { return (accel_config >> 3) & 0x03; }
  /// Self-test enable of axis 0..2 (x, y, z): bit 7-axis of GYRO_CONFIG / ACCEL_CONFIG.
  [[nodiscard]] bool gyro_self_test(int axis) const { return ((gyro_config >> (7 - axis)) & 1) != 0; }
  [[nodiscard]] bool accel_self_test(int axis) const { return ((accel_config >> (7 - axis)) & 1) != 0; }
  /// Output data rate: 1 kHz / (1 + SMPLRT_DIV). (The model always runs on the 1 kHz clock; the
  /// chip's 8 kHz modes of DLPF_CFG 0/7 are approximated by it, see docs/scenarios.md.)
  [[nodiscard]] double sample_rate_hz() const { return 1000.0 / (1.0 + smplrt_div); }
  /// Internal 1 kHz samples between two data-ready ticks.
  [[nodiscard]] int tick_divider() const { return 1 + smplrt_div; }

  /// Builds the register bytes from codes (self-test bits off).
  [[nodiscard]] static MpuConfig from_codes(int accel_fs_code, int gyro_fs_code, int dlpf_code,
                                            int accel_dlpf_code, int smplrt_div);
  friend bool operator==(const MpuConfig&, const MpuConfig&) = default;
};

/// What the firmware reads at one data-ready tick (registers 0x3B..0x48), as values.
struct MpuOutput {
  std::uint64_t tick = 0;  ///< data-ready tick number (internal sample index / tick_divider)
  double t_s = 0.0;        ///< simulated time of the tick (scenario clock)
  std::array<std::int16_t, 3> accel_raw{};  ///< ACCEL_XOUT..ZOUT, MPU frame
  std::int16_t temp_raw = 0;                ///< TEMP_OUT; degC = temp_raw / 333.87 + 21
  std::array<std::int16_t, 3> gyro_raw{};   ///< GYRO_XOUT..ZOUT, MPU frame
  /// The 14 bytes 0x3B..0x48 in register order (big-endian, high byte first).
  [[nodiscard]] std::array<std::uint8_t, 14> registers() const;
};

/// Factory (OTP) self-test codes: registers 0x00-0x02 (SELF_TEST_X/Y/Z_GYRO) and 0x0D-0x0F
/// (SELF_TEST_X/Y/Z_ACCEL). Factory response ST_OTP = 2620 / 2^FS * 1.01^(code - 1) (thesis 2.8).
struct MpuFactoryCodes {
  std::array<std::uint8_t, 3> gyro{};
  std::array<std::uint8_t, 3> accel{};
};

/// Factory self-test response of one code in LSB at full-scale code fs (thesis 2.8); 0 for code 0.
[[nodiscard]] double self_test_otp_lsb(std::uint8_t code, int fs_code);

/// Temperature sensor transfer (register map, TEMP_OUT: sensitivity 333.87 LSB/degC, 21 degC at 0).
inline constexpr double temp_lsb_per_degC = 333.87;
inline constexpr double temp_offset_degC = 21.0;

}  // namespace bbx::sim
