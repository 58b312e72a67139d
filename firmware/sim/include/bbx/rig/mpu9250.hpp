// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Register-level model of the MPU-9250 accelerometer/gyroscope as an I2C slave (register map
// RM-MPU-9250A-00 rev 1.6; product specification PS-MPU-9250A-01 rev 1.1). Modelled: reset values,
// register pointer with auto-increment, read-only registers, sample clock (SMPLRT_DIV, DLPF_CFG,
// FCHOICE), data-ready interrupt (INT_ENABLE.RAW_RDY_EN, INT_STATUS, INT_PIN_CFG ACTL / LATCH_INT_EN
// / INT_ANYRD_2CLEAR / BYPASS_EN), sleep and H_RESET, self-test enable bits (passed to the signal
// source), consistent burst reads. Not modelled: FIFO, I2C master, DMP, wake-on-motion, offsets
// registers (stored, not applied).
#include <bbx/rig/i2c_device.hpp>
#include <bbx/rig/signals.hpp>
#include <bbx/rig/timed_device.hpp>

#include <array>
#include <cstdint>
#include <optional>

namespace bbx::rig {

namespace mpu_reg {
inline constexpr std::uint8_t smplrt_div = 0x19, config = 0x1A, gyro_config = 0x1B,
                              accel_config = 0x1C, accel_config2 = 0x1D, int_pin_cfg = 0x37,
                              int_enable = 0x38, int_status = 0x3A, accel_xout_h = 0x3B,
                              gyro_zout_l = 0x48, user_ctrl = 0x6A, pwr_mgmt_1 = 0x6B,
                              who_am_i = 0x75;
}  // namespace mpu_reg

class Mpu9250 final : public I2cDevice, public TimedDevice {
 public:
  static constexpr std::uint8_t address = 0x68;  ///< AD0 low
  static constexpr double int_pulse_s = 50e-6;   ///< INT pulse width when not latched

  /// who_am_i: 0x71 for a genuine MPU-9250 (0x73 for the part the thesis's code expects).
  Mpu9250(SensorSignals& signals, std::uint8_t who_am_i = 0x71);

  [[nodiscard]] bool decodes(std::uint8_t addr7) const override { return addr7 == address; }
  bool start(std::uint8_t addr7, bool read, double t_s) override;
  bool write(std::uint8_t byte, double t_s) override;
  std::uint8_t read(double t_s) override;
  void stop(double t_s) override;

  [[nodiscard]] std::optional<double> next_event_s() const override;
  void advance_to(double t_s) override;

  /// Electrical level of the INT pin (true = high), honouring ACTL.
  [[nodiscard]] bool int_pin_high() const;
  /// INT_PIN_CFG.BYPASS_EN with the I2C master off: the AK8963 is on the host bus.
  [[nodiscard]] bool bypass_active() const;
  [[nodiscard]] MpuConfig config() const;
  /// Data-ready rate the current registers select (datasheet: SMPLRT_DIV applies only when
  /// FCHOICE = 11 and 0 < DLPF_CFG < 7; otherwise 8 kHz or 32 kHz).
  [[nodiscard]] double sample_rate_hz() const;
  /// First data-ready tick strictly after t_s. Ticks sit on the chip's internal sample clock
  /// started at t = 0 (1 kHz, 8 kHz or 32 kHz): internal sample k is a tick when
  /// k % (1 + SMPLRT_DIV) == 0 (the libs/sim timing model, docs/scenarios.md).
  [[nodiscard]] double next_tick_after(double t_s) const;

  // Counters for the rig report and tests.
  [[nodiscard]] std::uint64_t config_writes() const { return config_writes_; }
  [[nodiscard]] std::uint64_t samples_latched() const { return samples_; }
  [[nodiscard]] std::uint64_t int_status_reads() const { return int_status_reads_; }
  /// Simulated time of the last sample tick and of the last INT_STATUS read.
  [[nodiscard]] double last_sample_s() const { return last_sample_s_; }
  [[nodiscard]] const std::array<std::uint8_t, 128>& registers() const { return reg_; }

 private:
  void reset_registers();
  void latch_sample(double t_s);
  void write_register(std::uint8_t r, std::uint8_t v, double t_s);
  std::uint8_t read_register(std::uint8_t r);

  SensorSignals& signals_;
  std::uint8_t who_am_i_;
  std::array<std::uint8_t, 128> reg_{};
  std::array<std::uint8_t, 128> snapshot_{};  // burst-read view, taken at SLA+R
  std::uint8_t pointer_ = 0;
  bool expect_pointer_ = false;
  bool reading_ = false;
  double next_tick_s_ = 0.0;
  std::optional<double> pulse_end_s_;
  bool pulse_active_ = false;
  std::uint64_t samples_ = 0;
  std::uint64_t config_writes_ = 0;
  std::uint64_t int_status_reads_ = 0;
  double last_sample_s_ = -1.0;
};

}  // namespace bbx::rig
