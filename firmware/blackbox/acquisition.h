// Operation 1 (thesis 3.4.2 "Operação de coleta de dados"): power-on calibration, then on S (or
// the centre button) data-ready-driven sampling into the SRAM ring, crash trigger, post-trigger
// window, trigger record, copy of the SRAM image to the 24AA1025 pair, and the dump.
#pragma once
#include <stdint.h>

#include "defs.h"
#include "records.h"

namespace acq {

struct Settings {
  int16_t lim_accel_g = kDefaultTriggerAccelG;     // |a| > limit on any axis fires (A<g>)
  int16_t lim_gyro_dps = kDefaultTriggerGyroDps;   // |w| > limit on any axis fires (G<dps>)
  uint16_t post_trigger = kDefaultPostTriggerSamples;  // samples after the trigger sample (P<n>)
  bool stop_when_full = false;    // M1: stop when all 12,720 slots are used (thesis); M0: ring
  uint8_t ee_copy = 1;            // E0 never, E1 after a crash (default), E2 after every acquisition
  uint8_t dlpf = kOpDlpf;         // D<n>: operation DLPF code for gyro and accel
  bool rollover = true;           // R1: rollover trigger on (default); R0 off (bench handling)
};
extern Settings settings;
extern OpRecord op;  // record of the last acquisition (also in SRAM at 0x37E60)

void run();
// Copies the whole 256 kB SRAM image to the EEPROM pair with verification; true if every page
// was written and read back equal.
bool copy_to_eeprom();
// Re-reads the configuration area from the EEPROM copy (operation 2 dumps it).
bool load_from_eeprom();
void print_settings();

}  // namespace acq
