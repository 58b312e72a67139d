#include "console.h"

#include <avr/wdt.h>

#include "defs.h"
#include "leds.h"
#include "power.h"

namespace console {

Out out;

namespace {
uint8_t g_port = 0;
HardwareSerial& active() { return g_port == 2 ? static_cast<HardwareSerial&>(Serial2) : static_cast<HardwareSerial&>(Serial); }
}  // namespace

uint8_t port() { return g_port; }
void set_port(uint8_t p) { g_port = p == 2 ? 2 : 0; }

size_t Out::write(uint8_t c) {
  // HardwareSerial::write spins when its ring is full; sleep instead (the UDRE interrupt wakes us).
  // 20000 wake-ups (Timer0 alone gives one per 1.024 ms) bound the wait at UART2's 9600 Bd too.
  HardwareSerial& s = active();
  uint16_t guard = 0;
  while (s.availableForWrite() == 0 && guard < 20000) {
    power::idle();
    ++guard;
  }
  return s.write(c);
}

void begin_line(char kind) {
  out.write('#');
  out.write(kind);
  out.write(' ');
}
void info(const __FlashStringHelper* s) {
  begin_line('I');
  out.println(s);
}
void warn(const __FlashStringHelper* s) {
  begin_line('W');
  out.println(s);
}
void error(const __FlashStringHelper* s) {
  begin_line('E');
  out.println(s);
}
void prompt(const __FlashStringHelper* s) {
  begin_line('P');
  out.println(s);
}

void print_hex(uint32_t v, uint8_t digits) {
  for (int8_t i = int8_t(digits) - 1; i >= 0; --i) {
    const uint8_t nib = uint8_t((v >> (4 * i)) & 0xF);
    out.write(nib < 10 ? char('0' + nib) : char('A' + nib - 10));
  }
}

void flush() {
  HardwareSerial& s = active();
  const uint32_t t0 = millis();
  while (s.availableForWrite() < SERIAL_TX_BUFFER_SIZE - 1 && millis() - t0 < 200) power::idle();
  s.flush();
}

namespace {

char g_line[16];
uint8_t g_len = 0;
bool g_await_button = false;
bool g_overlong = false;

uint32_t g_last_key_ms = 0;
uint8_t g_key_prev = kBtnNone;
uint8_t g_key_stable = kBtnNone;

Button classify_mv(uint16_t mv) {
  // HARDWARE.md ladder levels, +-300 mV windows.
  struct Level {
    uint16_t mv;
    Button b;
  };
  static const Level kLevels[] = {{0, kBtnCenter}, {700, kBtnUp}, {1600, kBtnDown},
                                  {2500, kBtnLeft}, {3300, kBtnRight}};
  for (const Level& l : kLevels) {
    const int32_t d = int32_t(mv) - int32_t(l.mv);
    if (d >= -300 && d <= 300) return l.b;
  }
  return kBtnNone;
}

Button button_from_char(char c) {
  switch (c) {
    case 'c': return kBtnCenter;
    case 'u': return kBtnUp;
    case 'd': return kBtnDown;
    case 'l': return kBtnLeft;
    case 'r': return kBtnRight;
    default: return kBtnNone;
  }
}

bool parse_line(Event* e) {
  if (g_len == 0) return false;
  g_line[g_len] = '\0';
  const char c = g_line[0];
  bool digits = g_len > 1;
  int32_t v = 0;
  for (uint8_t i = 1; i < g_len; ++i) {
    if (g_line[i] < '0' || g_line[i] > '9') digits = false;
    else v = v * 10 + (g_line[i] - '0');
  }
  e->arg = v;
  e->kind = Kind::unknown;
  if (g_len == 1 && c == '?') e->kind = Kind::status;
  else if (digits) {
    switch (c) {
      case 't': e->kind = Kind::test_mode; break;
      case 'o': e->kind = Kind::op_mode; break;
      case 'A': e->kind = Kind::set_accel_threshold; break;
      case 'G': e->kind = Kind::set_gyro_threshold; break;
      case 'P': e->kind = Kind::set_post_trigger; break;
      case 'M': e->kind = Kind::set_ring_mode; break;
      case 'E': e->kind = Kind::set_eeprom_copy; break;
      case 'D': e->kind = Kind::set_dlpf; break;
      case 'R': e->kind = Kind::set_rollover; break;
      default: break;
    }
  }
  if (e->kind == Kind::unknown) {
    begin_line('E');
    out.print(F("unknown command: "));
    out.println(g_line);
  }
  g_len = 0;
  return true;
}

}  // namespace

void bluetooth_begin(uint32_t baud) {
  Serial2.begin(baud);
  PORTH |= _BV(PH0);  // RX2 pulled up: no module fitted must read as an idle line, not noise
}

void begin() {
  Serial.begin(kUsbBaud);
  bluetooth_begin(kBluetoothBaud);
  g_len = 0;
}

Button keypad_now() {
  const uint16_t adc = uint16_t(analogRead(kPinKeypad));
  return classify_mv(uint16_t((uint32_t(adc) * 5000UL + 511) / 1023UL));
}

void keypad_sync() {
  g_key_prev = g_key_stable = keypad_now();
  g_last_key_ms = millis();
}

// One received byte; true with an event. A line end makes `from` the output port before the
// command runs (its reply, errors included, goes back where it came from).
bool feed(char c, uint8_t from, Event* e) {
  if (g_await_button) {
    g_await_button = false;
    const Button b = button_from_char(c);
    if (b != kBtnNone) {
      e->kind = Kind::button;
      e->arg = b;
      return true;
    }
    begin_line('E');
    out.print(F("unknown button: b"));
    out.println(c);
    return false;
  }
  if (g_len == 0 && (c == 'S' || c == 'x' || c == 'X')) {  // act at once, no newline needed
    e->kind = (c == 'S') ? Kind::start : Kind::stop;
    e->arg = 0;
    return true;
  }
  if (g_len == 0 && c == 'b') {
    g_await_button = true;
    return false;
  }
  if (c == '\r' || c == '\n' || c == ' ') {
    if (g_len) g_port = from;
    if (g_overlong) {
      g_overlong = false;
      g_len = 0;
      error(F("command too long"));
      return false;
    }
    return parse_line(e);
  }
  if (g_len < sizeof g_line - 1) g_line[g_len++] = c;
  else g_overlong = true;
  return false;
}

bool poll(Event* e) {
  leds::poll();
  while (Serial.available() > 0)
    if (feed(char(Serial.read()), 0, e)) return true;
  while (Serial2.available() > 0)
    if (feed(char(Serial2.read()), 2, e)) return true;
  // Keypad: sample every 10 ms, report a press when two samples agree and differ from before.
  const uint32_t now = millis();
  if (now - g_last_key_ms >= 10) {
    g_last_key_ms = now;
    const uint8_t k = keypad_now();
    if (k == g_key_prev && k != g_key_stable) {
      g_key_stable = k;
      if (k != kBtnNone) {
        e->kind = Kind::button;
        e->arg = k;
        return true;
      }
    }
    g_key_prev = k;
  }
  return false;
}

const char* button_name(uint8_t b) {
  switch (b) {
    case kBtnCenter: return "centre";
    case kBtnUp: return "up";
    case kBtnDown: return "down";
    case kBtnLeft: return "left";
    case kBtnRight: return "right";
    default: return "none";
  }
}

bool wait_confirm() {
  Event e;
  while (true) {
    wdt_reset();
    if (poll(&e)) {
      if (e.kind == Kind::button || e.kind == Kind::start) return true;
      if (e.kind == Kind::stop) return false;
      warn(F("ignored: waiting for a button (b<c|u|d|l|r>, S) or x"));
    }
    power::idle();
  }
}

bool stop_requested(bool any_button) {
  Event e;
  while (poll(&e)) {
    if (e.kind == Kind::stop) return true;
    if (any_button && (e.kind == Kind::button || e.kind == Kind::start)) return true;
  }
  return false;
}

}  // namespace console
