// Two 24AA1025 I2C EEPROMs as one 256 kB store mirroring the SRAM map (thesis 3.2.1):
// chip c (0/1), block b (64 kB) at 7-bit address 0x50 | (b << 2) | c; 2-byte address; 128-byte
// pages; the chip NACKs its address during the ~5 ms internal write cycle (ACK polling).
#pragma once
#include <stdint.h>

#include "twi_bus.h"

namespace eeprom_ext {

constexpr uint32_t kBytes = 0x40000UL;

uint8_t i2c_address(uint32_t addr);
// Writes n <= 128 bytes inside one page, waits (bounded) for the write cycle, verifies by reading
// back; up to 3 attempts. Returns ok, or the failing status (nack_data also for a verify mismatch).
twi::Status write_page(uint32_t addr, const uint8_t* buf, uint8_t n);
twi::Status read(uint32_t addr, uint8_t* buf, uint8_t n);  // n <= 128, within one 64 kB block
// Which of the four blocks answer their address (bit 0: chip0/block0, 1: chip1/block0,
// 2: chip0/block1, 3: chip1/block1).
uint8_t probe_all();

struct Stats {
  uint16_t pages_written;
  uint16_t verify_failures;  // attempts whose read-back differed
  uint16_t busy_polls;       // NACKed address polls while a write cycle ran
};
extern Stats stats;

}  // namespace eeprom_ext
