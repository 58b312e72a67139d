// The four status LEDs (thesis section 3.1 item 6; pins are a bbx choice, firmware/README.md "LEDs"):
// PC0-PC3 = D37-D34, active high (LED + resistor to GND). Meanings:
//   1 ready   on: booted, every chip answered; blinking 2 Hz: a chip did not answer (see #E lines)
//   2 record  on while an acquisition records samples (from sample 0 to the stop)
//   3 gps     on while the GPS reports a valid fix (RMC status A, last epoch < 2 s old)
//   4 event   on from a crash trigger until the next acquisition starts; blinking 2 Hz once
//             the event was locked (delta-V >= 25 km/h or rollover, README "Events and locking")
#pragma once
#include <stdint.h>

namespace leds {

enum Led : uint8_t { kReady = 1, kRecord = 2, kGps = 3, kEvent = 4 };
enum class Mode : uint8_t { off, on, blink };

void begin();  // all off
void set(Led led, Mode m);
inline void set(Led led, bool on) { set(led, on ? Mode::on : Mode::off); }
// A GPS epoch closed: valid = RMC status 'A'.
void gps_epoch(bool valid);
// Blinking runs from a Timer1 interrupt (4 Hz). poll() is the GPS fix timeout, called from
// console::poll.
void poll();
// Test mode t1: direct drive, bypassing the modes above (restored by restore()).
void raw(uint8_t mask);
void restore();

}  // namespace leds
