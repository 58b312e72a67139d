// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Microchip 24AA1025 1 Mbit I2C EEPROM (datasheet DS20001941): control byte 1010 B0 A1 A0 R/W with
// the block select bit B0 (two 64 KiB blocks), 2-byte word address, 128-byte page writes that wrap
// inside the page, write cycle started by STOP during which the chip does not acknowledge its
// control byte (acknowledge polling), current-address / random / sequential reads (the address
// pointer rolls over inside the block). Erased cells read 0xFF. WP is taken as tied low.
#include <bbx/rig/i2c_device.hpp>

#include <cstdint>
#include <vector>

namespace bbx::rig {

class Eeprom24aa1025 final : public I2cDevice {
 public:
  static constexpr std::uint32_t size_bytes = 128u * 1024u;
  static constexpr std::uint32_t page_bytes = 128u;
  static constexpr double write_cycle_s = 5e-3;  ///< T_WC, datasheet maximum

  /// chip_select: the A1 A0 pins (0..3); the device answers 0x50|cs and 0x54|cs.
  explicit Eeprom24aa1025(std::uint8_t chip_select, double write_cycle = write_cycle_s);

  [[nodiscard]] bool decodes(std::uint8_t addr7) const override {
    return (addr7 & 0x7Bu) == (0x50u | chip_select_);
  }
  bool start(std::uint8_t addr7, bool read, double t_s) override;
  bool write(std::uint8_t byte, double t_s) override;
  std::uint8_t read(double t_s) override;
  void stop(double t_s) override;

  [[nodiscard]] const std::vector<std::uint8_t>& memory() const { return mem_; }
  [[nodiscard]] bool busy(double t_s) const { return t_s < busy_until_s_; }
  [[nodiscard]] std::uint64_t write_cycles() const { return write_cycles_; }
  [[nodiscard]] std::uint64_t busy_nacks() const { return busy_nacks_; }

 private:
  enum class Phase { idle, addr_hi, addr_lo, data, read };
  std::uint8_t chip_select_;
  double write_cycle_s_;
  std::vector<std::uint8_t> mem_;
  Phase phase_ = Phase::idle;
  std::uint32_t block_ = 0;    // 0 or 0x10000
  std::uint32_t pointer_ = 0;  // full 17-bit address
  std::vector<std::uint8_t> page_;
  std::vector<bool> page_dirty_;
  std::uint32_t page_base_ = 0;
  std::uint32_t page_offset_ = 0;
  bool have_data_ = false;
  double busy_until_s_ = -1.0;
  std::uint64_t write_cycles_ = 0;
  std::uint64_t busy_nacks_ = 0;
};

}  // namespace bbx::rig
