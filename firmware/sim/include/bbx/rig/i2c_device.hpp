// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A slave on the virtual I2C bus. The bus calls these in the order the master drives the wire:
// start (SLA+R/W, also for a repeated START), then write or read per byte, then stop.
#include <cstdint>

namespace bbx::rig {

class I2cDevice {
 public:
  virtual ~I2cDevice() = default;
  /// Does the device decode this 7-bit address right now (e.g. AK8963 only in bypass mode)?
  [[nodiscard]] virtual bool decodes(std::uint8_t addr7) const = 0;
  /// START or repeated START addressed to addr7; returns the ACK the device drives.
  virtual bool start(std::uint8_t addr7, bool read, double t_s) = 0;
  /// A byte from the master; returns ACK.
  virtual bool write(std::uint8_t byte, double t_s) = 0;
  /// The byte the device drives for the next master read.
  virtual std::uint8_t read(double t_s) = 0;
  /// STOP condition.
  virtual void stop(double t_s) = 0;
};

}  // namespace bbx::rig
