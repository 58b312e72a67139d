#include "power.h"

#include <Arduino.h>
#include <avr/interrupt.h>
#include <avr/sleep.h>
#include <avr/wdt.h>

namespace power {

bool sleep_until_set(const volatile bool* flag) {
  set_sleep_mode(SLEEP_MODE_IDLE);
  cli();
  if (!*flag) {
    sleep_enable();
    sei();  // the instruction after SEI runs before any pending interrupt: no lost wake-up
    sleep_cpu();
    sleep_disable();
  }
  sei();
  return *flag;
}

void idle() {
  set_sleep_mode(SLEEP_MODE_IDLE);
  cli();
  sleep_enable();
  sei();
  sleep_cpu();
  sleep_disable();
}

void delay_ms(uint32_t ms) {
  const uint32_t t0 = millis();
  while (millis() - t0 < ms) {
    wdt_reset();  // bounded wait: it cannot hide a hang
    idle();
  }
}

}  // namespace power
