// Idle sleep helpers: the CPU sleeps (SLEEP_MODE_IDLE) whenever it waits for an interrupt, so the
// per-sample CPU duty stays small and a simulator can skip the idle time. Timer0 (millis) wakes
// the core at least every 1.024 ms, so a bounded wait re-checks its deadline at that rate.
#pragma once
#include <stdint.h>

namespace power {

// Sleep once unless *flag is already set; returns the flag's value afterwards.
bool sleep_until_set(const volatile bool* flag);

// Sleep once (until the next interrupt).
void idle();

// Sleep-wait for ms milliseconds; feeds the watchdog (the wait is bounded).
void delay_ms(uint32_t ms);

}  // namespace power
