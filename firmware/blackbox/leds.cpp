#include "leds.h"

#include <Arduino.h>

namespace leds {

namespace {

constexpr uint16_t kBlinkHalfMs = 250;   // 2 Hz
constexpr uint16_t kGpsTimeoutMs = 2000;  // two missed 1 Hz epochs
Mode g_mode[5] = {Mode::off, Mode::off, Mode::off, Mode::off, Mode::off};
bool g_raw = false;
uint32_t g_gps_ms = 0;

inline uint8_t led_bit(uint8_t led) { return uint8_t(1 << (led - 1)); }  // LED k on PC(k-1)

void drive(uint8_t led, bool on) {
  if (on) PORTC |= led_bit(led);
  else PORTC &= uint8_t(~led_bit(led));
}

void apply(uint8_t led, uint32_t now) {
  const Mode m = g_mode[led];
  drive(led, m == Mode::on || (m == Mode::blink && ((now / kBlinkHalfMs) & 1) == 0));
}

}  // namespace

void begin() {
  PORTC &= 0xF0;
  DDRC |= 0x0F;
}

void set(Led led, Mode m) {
  g_mode[led] = m;
  if (!g_raw) apply(led, millis());
}

void gps_epoch(bool valid) {
  g_gps_ms = millis();
  set(kGps, valid);
}

void poll() {
  if (g_raw) return;
  const uint32_t now = millis();
  if (g_mode[kGps] == Mode::on && now - g_gps_ms > kGpsTimeoutMs) set(kGps, Mode::off);
  for (uint8_t k = 1; k <= 4; ++k)
    if (g_mode[k] == Mode::blink) apply(k, now);
}

void raw(uint8_t mask) {
  g_raw = true;
  PORTC = uint8_t((PORTC & 0xF0) | (mask & 0x0F));
}

void restore() {
  g_raw = false;
  const uint32_t now = millis();
  for (uint8_t k = 1; k <= 4; ++k) apply(k, now);
}

}  // namespace leds
