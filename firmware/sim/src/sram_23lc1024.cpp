// SPDX-License-Identifier: GPL-3.0-or-later
#include <bbx/rig/sram_23lc1024.hpp>

#include <random>

namespace bbx::rig {
namespace {
constexpr std::uint8_t op_read = 0x03, op_write = 0x02, op_rdmr = 0x05, op_wrmr = 0x01,
                       op_edio = 0x3B, op_eqio = 0x38, op_rstio = 0xFF;
constexpr std::uint8_t mode_page = 0x80, mode_seq = 0x40;  // 0x00 = byte mode
constexpr std::uint32_t page_bytes = 32;
}  // namespace

Sram23lc1024::Sram23lc1024(std::uint64_t power_up_seed) : mem_(size_bytes) {
  std::mt19937_64 rng(power_up_seed);
  for (auto& b : mem_) b = static_cast<std::uint8_t>(rng() & 0xFFu);
}

void Sram23lc1024::select(bool selected) {
  if (selected && !selected_) {
    phase_ = Phase::command;
    address_bytes_ = 0;
    byte_done_ = false;
  }
  selected_ = selected;
}

void Sram23lc1024::advance_pointer() {
  switch (mode_ & 0xC0u) {
    case mode_page:
      pointer_ = (pointer_ & ~(page_bytes - 1u)) | ((pointer_ + 1u) & (page_bytes - 1u));
      break;
    case mode_seq:
      pointer_ = (pointer_ + 1u) & (size_bytes - 1u);
      break;
    default:  // byte mode: one data byte per instruction
      byte_done_ = true;
      break;
  }
}

std::uint8_t Sram23lc1024::transfer(std::uint8_t mosi) {
  if (!selected_) return 0xFF;  // SO is high impedance; the bus reads the pull-up
  switch (phase_) {
    case Phase::command:
      opcode_ = mosi;
      if (mosi == op_read || mosi == op_write) {
        phase_ = Phase::address;
        address_bytes_ = 0;
        pointer_ = 0;
      } else if (mosi == op_rdmr) {
        phase_ = Phase::mode_read;
      } else if (mosi == op_wrmr) {
        phase_ = Phase::mode_write;
      } else if (mosi == op_edio || mosi == op_eqio || mosi == op_rstio) {
        phase_ = Phase::ignore;
      } else {
        ++protocol_errors_;
        phase_ = Phase::ignore;
      }
      return 0xFF;
    case Phase::address:
      pointer_ = ((pointer_ << 8) | mosi) & 0xFFFFFFu;
      if (++address_bytes_ == 3) {
        pointer_ &= size_bytes - 1u;  // A23..A17 are don't-care
        phase_ = Phase::data;
      }
      return 0xFF;
    case Phase::data: {
      if ((mode_ & 0xC0u) == 0xC0u) { ++protocol_errors_; return 0xFF; }  // reserved mode
      if (byte_done_) return 0xFF;
      std::uint8_t out = 0xFF;
      if (opcode_ == op_read) out = mem_[pointer_];
      else mem_[pointer_] = mosi;
      advance_pointer();
      return out;
    }
    case Phase::mode_read:
      return mode_;
    case Phase::mode_write:
      mode_ = static_cast<std::uint8_t>(mosi & 0xC0u);
      phase_ = Phase::ignore;
      return 0xFF;
    case Phase::ignore:
      return 0xFF;
  }
  return 0xFF;
}

}  // namespace bbx::rig
