// What the LCD shows (thesis section 3.4, Fig. 3.4 "Selecionar com LCD"): the mode menus, the live
// acquisition status, the factory calibration's prompts and the outcome of a mode. Texts are in
// Portuguese like the seed's interface (ASCII only: the HD44780 ROM A00 has no accented letters);
// the serial console stays in English. Layouts: firmware/README.md "LCD".
#pragma once
#include <Arduino.h>
#include <stdint.h>

#include "records.h"

namespace ui {

constexpr int8_t kOperationModes = 9, kTestModes = 17;

void menu(bool operation, int8_t selected);
void running(bool operation, int8_t n);  // "<mode name>" / "em execucao"
void lines(const __FlashStringHelper* l0, const __FlashStringHelper* l1,
           const __FlashStringHelper* l2 = nullptr, const __FlashStringHelper* l3 = nullptr);
void line(uint8_t row, const __FlashStringHelper* s);

// o1 acquisition. status_begin draws the frame; status_tick does at most one small update per
// call (call it once per sample with GPS-free periods only); trigger/ring flags are read from op.
void status_begin();
void status_tick(const OpRecord& op, uint32_t written, bool triggered, const char* samples_ascii);
void result(const OpRecord& op);  // after o1: why it stopped, event, lock, copy; then "Dump..."
void dump_state(bool done);

// o5 factory calibration.
void six_point(uint8_t k, uint8_t axis_dir);  // k 1..6; axis_dir 0..5 = X up, X down, ... Z down
void countdown(uint8_t seconds);

}  // namespace ui
