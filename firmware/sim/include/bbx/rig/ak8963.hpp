// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Register-level model of the AK8963 magnetometer (AKM datasheet MS1356-E-02): WIA/INFO, ST1
// DRDY/DOR, little-endian HXL..HZH, ST2 HOFL/BITM, CNTL1 modes (power-down, single, continuous
// 8 Hz / 100 Hz, self-test, fuse ROM access) and output bit, CNTL2 soft reset, ASTC, fuse ROM ASA
// (readable in fuse ROM access mode only, 0 otherwise), and the data protection of 6.4.3.2 (once
// data reading has started, registers are not updated until ST2 is read). The MPU-9250 gates its
// visibility on the host bus (bypass mode). External trigger mode never fires (no TRG pin).
#include <bbx/rig/i2c_device.hpp>
#include <bbx/rig/mpu9250.hpp>
#include <bbx/rig/signals.hpp>
#include <bbx/rig/timed_device.hpp>

#include <array>
#include <cstdint>
#include <optional>

namespace bbx::rig {

class Ak8963 final : public I2cDevice, public TimedDevice {
 public:
  static constexpr std::uint8_t address = 0x0C;
  static constexpr double measurement_s = 7.2e-3;  ///< datasheet typical measurement time

  /// gate: the MPU-9250 this die sits in; the AK8963 answers only in bypass mode.
  Ak8963(SensorSignals& signals, const Mpu9250& gate);

  [[nodiscard]] bool decodes(std::uint8_t addr7) const override {
    return addr7 == address && gate_.bypass_active();
  }
  bool start(std::uint8_t addr7, bool read, double t_s) override;
  bool write(std::uint8_t byte, double t_s) override;
  std::uint8_t read(double t_s) override;
  void stop(double t_s) override;

  [[nodiscard]] std::optional<double> next_event_s() const override { return next_meas_s_; }
  void advance_to(double t_s) override;

  [[nodiscard]] std::uint8_t mode() const { return reg_[0x0A] & 0x0F; }
  [[nodiscard]] std::uint64_t measurements() const { return measurements_; }
  [[nodiscard]] std::uint64_t overruns() const { return overruns_; }

 private:
  struct Measurement {
    MagReading reading;
    bool bits16 = false;
  };
  void reset_registers();
  void finish_measurement(double t_s);
  void store(const Measurement& m);
  void write_register(std::uint8_t r, std::uint8_t v, double t_s);
  void notify(double t_s);
  std::uint8_t read_register(std::uint8_t r);

  SensorSignals& signals_;
  const Mpu9250& gate_;
  std::array<std::uint8_t, 0x13> reg_{};
  std::uint8_t pointer_ = 0;
  bool expect_pointer_ = false;
  bool protected_ = false;                 // data read in progress (6.4.3.2)
  std::optional<Measurement> pending_;     // finished while protected
  std::optional<double> next_meas_s_;
  std::uint64_t measurements_ = 0;
  std::uint64_t overruns_ = 0;
};

}  // namespace bbx::rig
