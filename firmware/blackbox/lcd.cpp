#include "lcd.h"

#include <avr/interrupt.h>
#include <util/atomic.h>

#include "power.h"

namespace lcd {

namespace {

constexpr uint8_t kE = 0x01, kRs = 0x02, kBl = 0x08;  // PORTA bits (R/W = 0x04 stays low)
constexpr uint8_t kCells = kRows * kCols;
const uint8_t kRowBase[kRows] = {0x00, 0x40, 0x14, 0x54};  // 20x4 DDRAM map (2-line mode)

char g_shadow[kCells];
volatile uint8_t g_dirty[kCells / 8];
volatile uint8_t g_budget = kUnlimited;
uint8_t g_ac = 0xFF;  // controller address counter (0xFF: unknown)
uint8_t g_scan = 0;   // next cell to look at (round robin keeps writes sequential)

// One nibble: data and RS first, E high >= 450 ns (PWEH 230 ns at 5 V, 450 ns at 2.7 V), E low
// with the data still held; tAS (40 ns) and tDSW (80 ns) are met by the separate writes.
inline void nibble(uint8_t rs, uint8_t n) {
  const uint8_t v = uint8_t(kBl | rs | uint8_t(n << 4));
  PORTA = v;
  PORTA = uint8_t(v | kE);
  __builtin_avr_delay_cycles(7);
  PORTA = v;
  __builtin_avr_delay_cycles(8);  // tcycE >= 500 ns (1000 ns at 2.7 V) to the next rise
}

inline void send(uint8_t rs, uint8_t b) {
  nibble(rs, uint8_t(b >> 4));
  nibble(rs, uint8_t(b & 0x0F));
}

void command_wait(uint8_t b, uint16_t us) {
  send(0, b);
  delayMicroseconds(us);
}

uint8_t next_ac(uint8_t a) { return a == 0x27 ? 0x40 : a == 0x67 ? 0x00 : uint8_t(a + 1); }

inline void mark(uint8_t i) {
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { g_dirty[i >> 3] |= uint8_t(1 << (i & 7)); }
}

inline void kick() {
  if (g_budget) TIMSK2 |= _BV(OCIE2A);
}

}  // namespace

// One byte per interrupt: the next changed cell's address (if the controller is elsewhere) or
// its character.
ISR(TIMER2_COMPA_vect) {
  if (g_budget == 0) {
    TIMSK2 &= uint8_t(~_BV(OCIE2A));
    return;
  }
  uint8_t i = g_scan;
  uint8_t n = 0;
  while (!(g_dirty[i >> 3] & (1 << (i & 7)))) {
    if ((i & 7) == 0 && g_dirty[i >> 3] == 0) {  // skip a clean byte of 8 cells at once
      n = uint8_t(n + 8);
      i = uint8_t(i + 8);
    } else {
      ++n;
      ++i;
    }
    if (i >= kCells) i = 0;
    if (n >= kCells) {
      TIMSK2 &= uint8_t(~_BV(OCIE2A));
      return;
    }
  }
  const uint8_t row = i / kCols;
  const uint8_t addr = uint8_t(kRowBase[row] + (i - row * kCols));
  if (g_ac != addr) {
    send(0, uint8_t(0x80 | addr));  // Set DDRAM address
    g_ac = addr;
  } else {
    send(kRs, uint8_t(g_shadow[i]));
    g_dirty[i >> 3] &= uint8_t(~(1 << (i & 7)));
    g_ac = next_ac(addr);
    g_scan = uint8_t(i + 1 >= kCells ? 0 : i + 1);
  }
  if (g_budget != kUnlimited) --g_budget;
  // The next byte >= 100 us after this one even if this interrupt came late (another ISR).
  TCNT2 = 0;
  TIFR2 = _BV(OCF2A);
}

void begin() {
  DDRA = 0xFF;
  PORTA = kBl;
  // Initialisation by instruction (HD44780U Figure 24): > 15 ms after VCC reaches 4.5 V (40 ms
  // after 2.7 V), 0x3 three times with > 4.1 ms and > 100 us between, then 0x2 for 4 bits.
  while (millis() < 50) power::idle();
  nibble(0, 0x3);
  delayMicroseconds(4500);
  nibble(0, 0x3);
  delayMicroseconds(150);
  nibble(0, 0x3);
  delayMicroseconds(150);
  nibble(0, 0x2);
  delayMicroseconds(100);
  command_wait(0x28, 100);   // function set: 4 bits, 2 lines (the 20x4 map), 5x8 dots
  command_wait(0x08, 100);   // display off
  command_wait(0x01, 2000);  // clear (1.52 ms)
  command_wait(0x06, 100);   // entry mode: increment, no shift
  command_wait(0x0C, 100);   // display on, cursor off, blink off
  g_ac = 0x00;
  for (uint8_t i = 0; i < kCells; ++i) g_shadow[i] = ' ';
  for (uint8_t k = 0; k < sizeof g_dirty; ++k) g_dirty[k] = 0;
  // Timer2: CTC, clk/32 = 500 kHz, OCR2A 49 -> 100 us; the interrupt is on only while needed.
  TIMSK2 = 0;
  TCCR2A = _BV(WGM21);
  TCCR2B = _BV(CS21) | _BV(CS20);
  OCR2A = 49;
  TCNT2 = 0;
}

void put(uint8_t row, uint8_t col, char c) {
  if (row >= kRows || col >= kCols) return;
  const uint8_t i = uint8_t(row * kCols + col);
  if (g_shadow[i] == c) return;
  g_shadow[i] = c;
  mark(i);
  kick();
}

void clear() {
  for (uint8_t r = 0; r < kRows; ++r)
    for (uint8_t c = 0; c < kCols; ++c) put(r, c, ' ');
}

void text(uint8_t row, uint8_t col, const char* s) {
  while (*s && col < kCols) put(row, col++, *s++);
}

void text(uint8_t row, uint8_t col, const __FlashStringHelper* s) {
  const char* p = reinterpret_cast<const char*>(s);
  char c;
  while ((c = char(pgm_read_byte(p++))) != '\0' && col < kCols) put(row, col++, c);
}

void line(uint8_t row, const __FlashStringHelper* s) {
  const char* p = reinterpret_cast<const char*>(s);
  uint8_t col = 0;
  char c;
  while ((c = char(pgm_read_byte(p++))) != '\0' && col < kCols) put(row, col++, c);
  while (col < kCols) put(row, col++, ' ');
}

void number(uint8_t row, uint8_t col, uint32_t v, uint8_t width) {
  char buf[11];
  uint8_t n = 0;
  do {
    buf[n++] = char('0' + v % 10);
    v /= 10;
  } while (v && n < sizeof buf);
  for (uint8_t k = n; k < width; ++k) put(row, col++, ' ');
  while (n) put(row, col++, buf[--n]);
}

void number16(uint8_t row, uint8_t col, uint16_t v, uint8_t width) {
  char buf[5];
  uint8_t n = 0;
  do {
    buf[n++] = char('0' + v % 10);
    v = uint16_t(v / 10);
  } while (v && n < sizeof buf);
  for (uint8_t k = n; k < width; ++k) put(row, col++, ' ');
  while (n) put(row, col++, buf[--n]);
}

void grant(uint8_t bytes) {
  g_budget = bytes;
  if (bytes) {
    for (uint8_t k = 0; k < sizeof g_dirty; ++k)
      if (g_dirty[k]) {
        kick();
        break;
      }
  }
}

bool busy() {
  for (uint8_t k = 0; k < sizeof g_dirty; ++k)
    if (g_dirty[k]) return true;
  return false;
}

void flush() {
  grant(kUnlimited);
  const uint32_t t0 = millis();
  while (busy() && millis() - t0 < 100) power::idle();
}

}  // namespace lcd
