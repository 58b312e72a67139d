// SPDX-License-Identifier: GPL-3.0-or-later
#include <bbx/rig/eeprom_24aa1025.hpp>

#include <algorithm>

namespace bbx::rig {

Eeprom24aa1025::Eeprom24aa1025(std::uint8_t chip_select, double write_cycle)
    : chip_select_(chip_select & 0x03u), write_cycle_s_(write_cycle), mem_(size_bytes, 0xFF),
      page_(page_bytes, 0xFF), page_dirty_(page_bytes, false) {}

bool Eeprom24aa1025::start(std::uint8_t addr7, bool read, double t_s) {
  have_data_ = false;  // a repeated START abandons an unfinished page write (no STOP, no cycle)
  if (busy(t_s)) {
    ++busy_nacks_;
    phase_ = Phase::idle;
    return false;
  }
  block_ = (addr7 & 0x04u) != 0 ? 0x10000u : 0u;
  if (read) {
    // Current-address read: the pointer keeps its offset, the control byte picks the block.
    pointer_ = block_ | (pointer_ & 0xFFFFu);
    phase_ = Phase::read;
  } else {
    phase_ = Phase::addr_hi;
  }
  return true;
}

bool Eeprom24aa1025::write(std::uint8_t byte, double) {
  switch (phase_) {
    case Phase::addr_hi:
      pointer_ = block_ | (static_cast<std::uint32_t>(byte) << 8);
      phase_ = Phase::addr_lo;
      return true;
    case Phase::addr_lo:
      pointer_ |= byte;
      page_base_ = pointer_ & ~(page_bytes - 1u);
      page_offset_ = pointer_ & (page_bytes - 1u);
      std::fill(page_dirty_.begin(), page_dirty_.end(), false);
      phase_ = Phase::data;
      return true;
    case Phase::data:
      page_[page_offset_] = byte;
      page_dirty_[page_offset_] = true;
      page_offset_ = (page_offset_ + 1u) & (page_bytes - 1u);  // wraps inside the page
      have_data_ = true;
      return true;
    case Phase::read:
    case Phase::idle:
      return false;
  }
  return false;
}

std::uint8_t Eeprom24aa1025::read(double) {
  if (phase_ != Phase::read) return 0xFF;
  const std::uint8_t v = mem_[pointer_];
  pointer_ = block_ | ((pointer_ + 1u) & 0xFFFFu);
  return v;
}

void Eeprom24aa1025::stop(double t_s) {
  if (phase_ == Phase::data && have_data_) {
    for (std::uint32_t i = 0; i < page_bytes; ++i)
      if (page_dirty_[i]) mem_[page_base_ + i] = page_[i];
    pointer_ = page_base_ + page_offset_;
    busy_until_s_ = t_s + write_cycle_s_;
    ++write_cycles_;
  } else if (phase_ == Phase::data) {
    pointer_ = page_base_ + page_offset_;  // address set for a following current-address read
  }
  have_data_ = false;
  phase_ = Phase::idle;
}

}  // namespace bbx::rig
