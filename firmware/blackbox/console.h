// The console on UART0 (USB, 115200 8N1) and UART2 (Bluetooth module, 9600 8N1, the HC-05 data
// mode default; Defs.h "UART0 and UART2 integrated"): output that sleeps instead of spinning while
// the TX buffer is full, message prefixes, the serial command parser and the analog keypad
// (HARDWARE.md). Input is read from both ports; output goes to the port the last command line
// came from (UART0 after reset), so a dump is printed to the port that asked for it. Commands are
// listed in firmware/README.md.
#pragma once
#include <Arduino.h>
#include <stdint.h>

namespace console {

constexpr uint32_t kUsbBaud = 115200;
constexpr uint32_t kBluetoothBaud = 9600;     // HC-05 data mode default
constexpr uint32_t kBluetoothAtBaud = 38400;  // HC-05 AT mode (KEY high at power-on), t14

// Print sink over the active port (Serial or Serial2) that idles the CPU while its TX ring is full.
class Out : public Print {
 public:
  size_t write(uint8_t c) override;
  using Print::write;
};
extern Out out;

// Message lines: "#I " info, "#W " warning, "#E " error, "#P " prompt (waits for the user).
void info(const __FlashStringHelper* s);
void warn(const __FlashStringHelper* s);
void error(const __FlashStringHelper* s);
void prompt(const __FlashStringHelper* s);
void begin_line(char kind);  // prints "#<kind> " for messages with values; end with out.println()
void print_hex(uint32_t v, uint8_t digits);
void flush();  // waits (sleeping, bounded) until the TX ring is empty

enum class Kind : uint8_t {
  none,
  test_mode,   // t<n>
  op_mode,     // o<n>
  start,       // S
  stop,        // x (also X)
  button,      // b<c|u|d|l|r> or the keypad; arg = Button
  set_accel_threshold,  // A<g>
  set_gyro_threshold,   // G<dps>
  set_post_trigger,     // P<samples>
  set_ring_mode,        // M<0|1>
  set_eeprom_copy,      // E<0|1|2>
  set_dlpf,             // D<0..6>
  set_rollover,         // R<0|1>: rollover trigger off / on (firmware 2)
  status,               // ?  (prints the settings and health counters)
  unknown,
};
enum Button : uint8_t { kBtnNone = 0, kBtnCenter, kBtnUp, kBtnDown, kBtnLeft, kBtnRight };

struct Event {
  Kind kind;
  int32_t arg;
};

void begin();
void bluetooth_begin(uint32_t baud);  // (re)starts UART2 at baud, RX2 pulled up
// Active output port: 0 (UART0) or 2 (UART2). set_port is for modes that talk to one side only.
uint8_t port();
void set_port(uint8_t p);
// Non-blocking: consumes pending UART0 bytes and samples the keypad (at most every 10 ms).
// Returns true with one event when one is ready.
bool poll(Event* e);
// Keypad level now (no debouncing), for the power-on "centre held" check.
Button keypad_now();
// Takes the current level as already reported (a button held at power-on is not a press).
void keypad_sync();
const char* button_name(uint8_t b);

// Waits (sleeping, feeding the watchdog) for any button (keypad or b<k>) or S; false if x was
// received instead. Other events are ignored with a warning.
bool wait_confirm();
// True once 'x' (or a button when any_button is set) arrives; never blocks.
bool stop_requested(bool any_button);

}  // namespace console
