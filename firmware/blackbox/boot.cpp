// Code that runs before the C runtime has set up .data and .bss (section .init3).
#include <avr/io.h>
#include <avr/wdt.h>
#include <stdint.h>

extern uint8_t _end;

// Keep the reset cause in GPIOR0 (read by setup() and stored in the acquisition record), stop a
// watchdog that caused the reset (it stays armed across a reset), and paint the free RAM with
// 0xC5 so the stack high-water mark can be measured (modes::stack_free_bytes). Naked: a function
// in .init3 falls through to .init4 instead of returning. Compiled without -fstack-usage.
void early_init() __attribute__((naked, used, section(".init3")));
void early_init() {
  GPIOR0 = MCUSR;
  MCUSR = 0;
  wdt_disable();
  for (uint8_t* p = &_end; p < reinterpret_cast<uint8_t*>(RAMEND - 64); ++p) *p = 0xC5;
}
