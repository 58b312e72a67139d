// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Microchip 23LC1024 1 Mbit SPI SRAM (datasheet DS20005142): SPI mode 0/3, MSB first; READ 0x03,
// WRITE 0x02, RDMR 0x05, WRMR 0x01, 24-bit address (17 bits decoded); byte, page (32 bytes, wraps
// inside the page) and sequential (wraps at the end of the array; the power-on default, 0x40)
// modes. EDIO/EQIO/RSTIO are SPI-only no-ops here (dual/quad I/O is not wired on the board).
// Power-up contents are undefined on the real chip: they are filled from a seed.
#include <cstdint>
#include <vector>

namespace bbx::rig {

class Sram23lc1024 {
 public:
  static constexpr std::uint32_t size_bytes = 128u * 1024u;
  explicit Sram23lc1024(std::uint64_t power_up_seed);

  /// Chip select edge (true = selected, i.e. CS low). Deselecting ends the instruction.
  void select(bool selected);
  [[nodiscard]] bool selected() const { return selected_; }
  /// One full-duplex byte while selected: returns what the chip drives on SO.
  std::uint8_t transfer(std::uint8_t mosi);

  [[nodiscard]] std::uint8_t mode_register() const { return mode_; }
  [[nodiscard]] const std::vector<std::uint8_t>& memory() const { return mem_; }
  /// Bytes of an instruction the model did not understand (unknown opcode, reserved mode).
  [[nodiscard]] std::uint64_t protocol_errors() const { return protocol_errors_; }

 private:
  enum class Phase { command, address, data, mode_read, mode_write, ignore };
  void advance_pointer();
  std::vector<std::uint8_t> mem_;
  std::uint8_t mode_ = 0x40;
  bool selected_ = false;
  Phase phase_ = Phase::command;
  std::uint8_t opcode_ = 0;
  int address_bytes_ = 0;
  std::uint32_t pointer_ = 0;
  bool byte_done_ = false;
  std::uint64_t protocol_errors_ = 0;
};

}  // namespace bbx::rig
