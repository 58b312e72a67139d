// NMEA reader on UART3 (9600 8N1). Sentences are checked (framing, length, checksum) and their
// fields copied as ASCII into the source's gps_dados[128] layout (Defs.h lines 321-340). While
// recording, one 128-byte record is stored in the SRAM GPS area (a ring of 256) at every valid
// RMC sentence, with the SRAM address of the newest MPU record at that moment.
#pragma once
#include <stdint.h>

namespace gps {

struct Stats {
  uint16_t sentences_ok;
  uint16_t sentences_bad;  // bad checksum, missing '*', over-long, bad field, non-printable byte
  uint16_t records;        // records stored since begin_recording()
};
extern Stats stats;

void begin();
// Drains UART3. mpu_addr: SRAM address of the newest MPU record (stored with each GPS record).
// When echo is set every received byte is copied to UART0 (test modes 9 and 11).
void poll(uint32_t mpu_addr, bool echo);
void begin_recording();
void end_recording();
uint32_t next_record_addr();   // address the next record would take
uint32_t last_record_addr();   // address of the newest record (kGpsAreaStart if none)

// Latest fields (NUL-terminated ASCII), for the trigger record and the factory date.
const char* date_ddmmyy();   // "" until an RMC with a date arrived
const char* time_hhmmss();
const uint8_t* current();    // the 128-byte gps_dados working copy
void print_current();        // one "#I gps ..." line (test mode 10)

}  // namespace gps
