// NMEA reader on UART3 (9600 8N1) with epoch assembly. Sentences are checked (framing, length,
// checksum) and their fields copied as ASCII into the source's gps_dados[128] layout (Defs.h
// lines 321-340). Sentences of one fix epoch (RMC, VTG, GGA, GSA; README "GPS") are gathered into
// one record that never mixes two epochs; while recording, each closed epoch is stored in the
// SRAM GPS area (a ring of 256) with the SRAM address of the newest MPU record, a mask of the
// sentences it holds, the sample number at which each sentence's '$' was read, and the PPS edge
// of that second (D3 = INT5) as sample number + microseconds after that sample's data-ready edge.
#pragma once
#include <stdint.h>

namespace gps {

struct Stats {
  uint16_t sentences_ok;
  uint16_t sentences_bad;  // bad checksum, missing '*', over-long, bad field, non-printable byte
  uint16_t records;        // records stored since begin_recording()
  uint16_t incomplete;     // stored epochs missing one of RMC/VTG/GGA/GSA (fields left empty)
  uint16_t orphans;        // untimed sentences (VTG/GSA) that matched no timed epoch: dropped
  uint16_t pps_edges;      // PPS rising edges seen while recording
};
extern Stats stats;

// Sentence bits of the record mask (gpsoff::MASK); kPps: the PPS stamp is valid.
enum : uint8_t { kRmc = 1, kVtg = 2, kGga = 4, kGsa = 8, kPps = 16 };

void begin();
// Drains UART3. mpu_addr: SRAM address of the newest MPU record (stored with each GPS record);
// sample: its sample number (0-based since 'S'); edges: mpu::data_ready_edges() captured for
// that sample (maps a PPS edge to a sample). When echo is set every received byte is copied to
// UART0 (test modes 9 and 11).
// defer: this sample already carries rollover soft-float work; a sentence completed now is parsed
// at the next call (bytes are still read, so '$' stamps keep their sample). Returns true when
// this call parsed a sentence or closed an epoch (the costly part: the acquisition keeps the LCD
// refresh out of such sample periods).
bool poll(uint32_t mpu_addr, uint32_t sample, uint32_t edges, bool echo, bool defer = false);
inline void poll_idle(bool echo = false) { poll(0xFFFFFUL, 0, 0, echo); }
void begin_recording();
void end_recording(uint32_t mpu_addr);  // closes (and stores) the open epoch
uint32_t next_record_addr();   // address the next record would take
uint32_t last_record_addr();   // address of the newest record (kGpsAreaStart if none)

// Fields of the last closed epoch (NUL-terminated ASCII), for the trigger record and the factory
// date.
const char* date_ddmmyy();   // "" until an RMC with a date arrived
const char* time_hhmmss();
void print_current();        // one "#I gps ..." line (test mode 10)
// Last closed epoch: '-' none yet, 'V' no valid fix (RMC status V or GSA fix 1), '2' / '3' the
// GSA fix type, 'A' valid without GSA.
char fix_char();

}  // namespace gps
