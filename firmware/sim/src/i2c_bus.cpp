// SPDX-License-Identifier: GPL-3.0-or-later
#include <bbx/rig/i2c_bus.hpp>

namespace bbx::rig {

bool I2cBus::start(std::uint8_t sla, double t_s) {
  ++stats_.starts;
  const auto addr7 = static_cast<std::uint8_t>(sla >> 1);
  const bool read = (sla & 1u) != 0;
  active_ = nullptr;
  for (I2cDevice* d : devices_) {
    if (d->decodes(addr7)) {
      if (d->start(addr7, read, t_s)) active_ = d;
      break;
    }
  }
  if (active_ == nullptr) ++stats_.address_nacks;
  return active_ != nullptr;
}

bool I2cBus::write(std::uint8_t byte, double t_s) {
  ++stats_.bytes_written;
  return active_ != nullptr && active_->write(byte, t_s);
}

std::uint8_t I2cBus::read(double t_s) {
  ++stats_.bytes_read;
  return active_ != nullptr ? active_->read(t_s) : std::uint8_t{0xFF};
}

void I2cBus::stop(double t_s) {
  ++stats_.stops;
  if (active_ != nullptr) active_->stop(t_s);
  active_ = nullptr;
}

}  // namespace bbx::rig
