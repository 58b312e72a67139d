#include "leds.h"

#include <Arduino.h>
#include <avr/interrupt.h>
#include <util/atomic.h>

namespace leds {

namespace {

constexpr uint16_t kGpsTimeoutMs = 2000;  // two missed 1 Hz epochs
volatile Mode g_mode[5] = {Mode::off, Mode::off, Mode::off, Mode::off, Mode::off};
volatile bool g_raw = false;
volatile bool g_blink_phase = true;  // Timer1 flips it every 250 ms (2 Hz blinking)
uint32_t g_gps_ms = 0;

inline uint8_t led_bit(uint8_t led) { return uint8_t(1 << (led - 1)); }  // LED k on PC(k-1)

void drive(uint8_t led, bool on) {
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {  // the Timer1 interrupt writes PORTC too
    if (on) PORTC |= led_bit(led);
    else PORTC &= uint8_t(~led_bit(led));
  }
}

void apply(uint8_t led) {
  const Mode m = g_mode[led];
  drive(led, m == Mode::on || (m == Mode::blink && g_blink_phase));
}

}  // namespace

// 4 Hz: the blink phase, independent of what the main loop is doing (a dump, an EEPROM copy).
ISR(TIMER1_COMPA_vect) {
  g_blink_phase = !g_blink_phase;
  if (g_raw) return;
  for (uint8_t k = 1; k <= 4; ++k)
    if (g_mode[k] == Mode::blink) apply(k);
}

void begin() {
  PORTC &= 0xF0;
  DDRC |= 0x0F;
  // Timer1 CTC, clk/256 = 62.5 kHz, OCR1A 15624 -> 250 ms.
  TCCR1A = 0;
  TCCR1B = _BV(WGM12) | _BV(CS12);
  OCR1A = 15624;
  TCNT1 = 0;
  TIMSK1 = _BV(OCIE1A);
}

void set(Led led, Mode m) {
  g_mode[led] = m;
  if (!g_raw) apply(led);
}

void gps_epoch(bool valid) {
  g_gps_ms = millis();
  set(kGps, valid);
}

void poll() {
  if (g_raw) return;
  if (g_mode[kGps] == Mode::on && millis() - g_gps_ms > kGpsTimeoutMs) set(kGps, Mode::off);
}

void raw(uint8_t mask) {
  g_raw = true;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { PORTC = uint8_t((PORTC & 0xF0) | (mask & 0x0F)); }
}

void restore() {
  g_raw = false;
  for (uint8_t k = 1; k <= 4; ++k) apply(k);
}

}  // namespace leds
