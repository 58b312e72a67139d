// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The board's I2C bus: routes each addressed transfer to the one slave that decodes the address
// (none -> NACK, as the pull-ups read on an empty address), and counts traffic for the report.
#include <bbx/rig/i2c_device.hpp>

#include <cstdint>
#include <vector>

namespace bbx::rig {

struct I2cStats {
  std::uint64_t starts = 0;
  std::uint64_t address_nacks = 0;  ///< SLA+R/W nobody (or a busy device) acknowledged
  std::uint64_t bytes_written = 0;
  std::uint64_t bytes_read = 0;
  std::uint64_t stops = 0;
};

class I2cBus {
 public:
  void attach(I2cDevice& device) { devices_.push_back(&device); }
  /// START / repeated START with the 8-bit SLA byte; returns ACK.
  bool start(std::uint8_t sla, double t_s);
  bool write(std::uint8_t byte, double t_s);
  std::uint8_t read(double t_s);
  void stop(double t_s);
  [[nodiscard]] const I2cStats& stats() const { return stats_; }

 private:
  std::vector<I2cDevice*> devices_;
  I2cDevice* active_ = nullptr;
  I2cStats stats_;
};

}  // namespace bbx::rig
