// HD44780-compatible 20x4 character LCD, 4-bit, write-only (R/W held low), on port A:
// PA0 = D22 = E, PA1 = D23 = RS, PA2 = D24 = R/W, PA3 = D25 = backlight, PA4-PA7 = D26-D29 =
// DB4-DB7 (Defs.h LCD_E 1, LCD_RS 2, LCD_RW 4, LCD_BL 8 are the low bits of one port).
// Text goes into a shadow buffer; a Timer2 interrupt every 100 us (thesis section 3.4: Timer2 drives the
// LCD) sends one byte of the cells that changed (a DDRAM address or a character). 100 us covers
// the 37 us execution time (HD44780U Table 6, fOSC 270 kHz) down to fOSC ~100 kHz; clear and
// home (1.52 ms) are used only at begin(). The refresh can be limited to a number of bytes
// (grant): the acquisition allows a few per 10 ms sample, none in samples with GPS work.
#pragma once
#include <Arduino.h>
#include <stdint.h>

namespace lcd {

constexpr uint8_t kRows = 4, kCols = 20;
constexpr uint8_t kUnlimited = 0xFF;
constexpr char kArrowRight = char(0x7E);  // ROM A00 (Defs.h LCD_SETA_DIR)
constexpr char kArrowLeft = char(0x7F);   // (LCD_SETA_ESQ)

void begin();  // initialisation by instruction (datasheet Figure 24), blocking, about 60 ms
// Shadow-buffer writes (never block; the refresh sends only cells that changed).
void clear();
void put(uint8_t row, uint8_t col, char c);
void text(uint8_t row, uint8_t col, const char* s);                // RAM string, clipped at the line end
void text(uint8_t row, uint8_t col, const __FlashStringHelper* s);  // flash string
void line(uint8_t row, const __FlashStringHelper* s);              // whole line, padded with spaces
void number(uint8_t row, uint8_t col, uint32_t v, uint8_t width);  // right-aligned, space padded
void number16(uint8_t row, uint8_t col, uint16_t v, uint8_t width);  // the same, 16-bit division
// Refresh budget: bytes the refresh may send from now on (kUnlimited: no limit, the default).
void grant(uint8_t bytes);
bool busy();  // cells still to send
// Waits (sleeping, bounded to 100 ms) until the shadow buffer is on the glass; unlimited budget.
void flush();

}  // namespace lcd
