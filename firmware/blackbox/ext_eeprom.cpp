#include "ext_eeprom.h"

#include <Arduino.h>

#include "defs.h"
#include "power.h"

namespace eeprom_ext {

Stats stats = {0, 0, 0};

uint8_t i2c_address(uint32_t addr) {
  const uint8_t chip = uint8_t((addr >> 17) & 1);
  const uint8_t block = uint8_t((addr >> 16) & 1);
  return uint8_t(kEepromBase | (block << 2) | chip);
}

namespace {

// ACK polling after a page write (24AA1025 datasheet 7.0): the device NACKs until the cycle ends.
twi::Status wait_ready(uint8_t dev) {
  const uint32_t t0 = millis();
  while (true) {
    const twi::Status s = twi::probe(dev);
    if (s == twi::Status::ok) return s;
    if (s != twi::Status::nack_address) return s;
    ++stats.busy_polls;
    if (millis() - t0 > 20) return twi::Status::timeout;  // datasheet maximum is 5 ms
    power::idle();  // next poll after the next interrupt (<= 1 ms)
  }
}

}  // namespace

twi::Status read(uint32_t addr, uint8_t* buf, uint8_t n) {
  const uint8_t dev = i2c_address(addr);
  const uint8_t a[2] = {uint8_t(addr >> 8), uint8_t(addr)};
  twi::Status s = twi::Status::ok;
  for (uint8_t i = 0; i < 3; ++i) {
    s = twi::transfer(dev, a, 2, nullptr, 0, buf, n);
    if (s == twi::Status::ok) break;
    if (s == twi::Status::nack_address) wait_ready(dev);
  }
  return s;
}

twi::Status write_page(uint32_t addr, const uint8_t* buf, uint8_t n) {
  const uint8_t dev = i2c_address(addr);
  const uint8_t a[2] = {uint8_t(addr >> 8), uint8_t(addr)};
  uint8_t back[kEepromPage];
  twi::Status s = twi::Status::ok;
  for (uint8_t attempt = 0; attempt < 3; ++attempt) {
    s = wait_ready(dev);
    if (s != twi::Status::ok) continue;
    s = twi::transfer(dev, a, 2, buf, n, nullptr, 0);
    if (s != twi::Status::ok) continue;
    s = wait_ready(dev);
    if (s != twi::Status::ok) continue;
    s = twi::transfer(dev, a, 2, nullptr, 0, back, n);
    if (s != twi::Status::ok) continue;
    bool same = true;
    for (uint8_t i = 0; i < n; ++i) same = same && back[i] == buf[i];
    if (same) {
      ++stats.pages_written;
      return twi::Status::ok;
    }
    ++stats.verify_failures;
    s = twi::Status::nack_data;
  }
  return s;
}

uint8_t probe_all() {
  uint8_t m = 0;
  for (uint8_t i = 0; i < 4; ++i) {
    const uint8_t dev = uint8_t(kEepromBase | ((i >> 1) << 2) | (i & 1));
    if (twi::probe(dev) == twi::Status::ok) m |= uint8_t(1 << i);
  }
  return m;
}

}  // namespace eeprom_ext
