// Interrupt-driven TWI (I2C) master with bounded waits. Written for bbx because the Wire library
// of arduino-core-avr 1.8.7 waits without a timeout by default, and a polled driver trips simavr's
// TWI model (TWINT not cleared on write-1, status 0x28 instead of 0x18 after SLA+W).
// One transfer = optional write phase (two buffers, sent back to back) followed by an optional
// read phase after a repeated START; the caller sleeps while the ISR runs the bus.
#pragma once
#include <stdint.h>

namespace twi {

enum class Status : uint8_t {
  ok = 0,
  nack_address = 1,  // no device answered its address (absent, or EEPROM busy writing)
  nack_data = 2,     // device refused a data byte
  arbitration = 3,   // lost arbitration (another master or line noise)
  bus_error = 4,     // illegal START/STOP seen by the hardware
  timeout = 5,       // transfer did not finish in time; the TWI unit was reset
};

void begin(uint32_t scl_hz);

// Write w1 then w2 (either may be empty), then, if rn > 0, repeated START and read rn bytes.
Status transfer(uint8_t addr7, const uint8_t* w1, uint8_t w1n, const uint8_t* w2, uint8_t w2n,
                uint8_t* r, uint8_t rn);

inline Status write_reg(uint8_t addr7, uint8_t reg, uint8_t value) {
  uint8_t b[2] = {reg, value};
  return transfer(addr7, b, 2, nullptr, 0, nullptr, 0);
}
inline Status read_regs(uint8_t addr7, uint8_t reg, uint8_t* r, uint8_t rn) {
  return transfer(addr7, &reg, 1, nullptr, 0, r, rn);
}
inline Status probe(uint8_t addr7) { return transfer(addr7, nullptr, 0, nullptr, 0, nullptr, 0); }

const char* status_name(Status s);  // static string, for console messages

// Counters since boot (read by the dump's health fields).
struct Stats {
  uint16_t transfers_failed;
  uint16_t timeouts;
};
extern Stats stats;

}  // namespace twi
