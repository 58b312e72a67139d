// Two 23LC1024 SPI SRAMs (CS D49 -> 0x00000-0x1FFFF, CS D48 -> 0x20000-0x3FFFF) as one 256 kB
// byte-addressed store, sequential mode (HARDWARE.md, thesis 3.2.1).
#pragma once
#include <stdint.h>

namespace sram {

// Sets sequential mode on both chips and reads the mode back; bit i of the result = chip i OK.
uint8_t begin();
void write(uint32_t addr, const uint8_t* buf, uint16_t n);
void read(uint32_t addr, uint8_t* buf, uint16_t n);
void fill(uint32_t addr, uint8_t value, uint32_t n);

}  // namespace sram
