#include "gps.h"

#include <Arduino.h>
#include <string.h>

#include "console.h"
#include "defs.h"
#include "leds.h"
#include "mpu9250.h"
#include "spi_sram.h"

namespace gps {

Stats stats = {0, 0, 0, 0, 0, 0};

namespace {

constexpr uint8_t kMaxSentence = 100;  // NMEA 0183 limits a sentence to 82 characters
// An epoch's sentences come back to back (a burst); a 200 ms silence ends the burst. At 9600 Bd
// a byte takes 1.04 ms, so no receiver pauses that long inside one epoch's output.
constexpr uint16_t kBurstGapMs = 200;
char g_line[kMaxSentence + 1];
uint8_t g_len = 0;
bool g_in_sentence = false;
bool g_discard = false;
uint32_t g_dollar_sample = 0;  // sample number when this sentence's '$' was read
uint32_t g_apply_dollar = 0;   // that of the sentence being applied
// A sentence completed in a sample with rollover soft-float work waits here for the next call
// (README "Resource use": no sample carries both); the reading of bytes goes on meanwhile.
char g_pending[kMaxSentence + 1];
bool g_has_pending = false;
uint32_t g_pending_dollar = 0;

uint8_t g_rec[kGpsRecordBytes];   // epoch being assembled (gps_dados layout + v2 bytes)
uint8_t g_last[kGpsRecordBytes];  // last closed epoch
bool g_open = false;
bool g_timed = false;             // the open epoch has its fix time (RMC, GGA or GLL)
char g_time[11];                  // that time, as received
uint32_t g_last_byte_ms = 0;
bool g_recording = false;
uint16_t g_next_slot = 0;
bool g_worked = false;  // poll() parsed a sentence or closed an epoch

// PPS: the ISR stamps the data-ready edge count and the microseconds since that edge.
volatile bool g_pps = false;
volatile uint32_t g_pps_edges = 0;
volatile uint32_t g_pps_us = 0;
bool g_pps_pending = false;        // a PPS not yet given to an epoch
uint32_t g_pps_sample = 0;
uint16_t g_pps_offset_us = 0;
uint32_t g_pps_ms = 0;

void on_pps() {
  uint32_t e, us;
  mpu::edge_snapshot_isr(&e, &us);
  g_pps_edges = e;
  g_pps_us = us;
  g_pps = true;
}

int8_t hex_value(char c) {
  if (c >= '0' && c <= '9') return int8_t(c - '0');
  if (c >= 'A' && c <= 'F') return int8_t(c - 'A' + 10);
  if (c >= 'a' && c <= 'f') return int8_t(c - 'a' + 10);
  return -1;
}

// Pointers to the start of each comma-separated field (fields are split in place).
constexpr uint8_t kMaxFields = 24;
char* g_field[kMaxFields];
uint8_t g_nfields = 0;

void split(char* body) {
  g_nfields = 0;
  g_field[g_nfields++] = body;
  for (char* p = body; *p; ++p) {
    if (*p == ',') {
      *p = '\0';
      if (g_nfields < kMaxFields) g_field[g_nfields++] = p + 1;
    }
  }
}

const char* field(uint8_t i) { return i < g_nfields ? g_field[i] : ""; }

bool fits(uint8_t size, uint8_t i) { return strlen(field(i)) + 1 <= size; }
void put(uint8_t off, uint8_t size, uint8_t i) {
  const char* f = field(i);
  memset(&g_rec[off], 0, size);
  memcpy(&g_rec[off], f, strlen(f));
}

void put24(uint8_t off, uint32_t v) {
  g_rec[off] = uint8_t(v);
  g_rec[off + 1] = uint8_t(v >> 8);
  g_rec[off + 2] = uint8_t(v >> 16);
}

struct Slot {
  uint8_t off, size, field;
};
// Field copies per sentence type: (gps_dados offset, slot size with NUL, NMEA field number).
const Slot kRmcSlots[] PROGMEM = {{gpsoff::TIME, 11, 1},     {gpsoff::STATUS, 2, 2}, {gpsoff::LAT, 11, 3},
                                  {gpsoff::NS, 2, 4},        {gpsoff::LON, 12, 5},   {gpsoff::EW, 2, 6},
                                  {gpsoff::SPEED_KN, 8, 7},  {gpsoff::COURSE, 8, 8}, {gpsoff::DATE, 7, 9}};
const Slot kVtgSlots[] PROGMEM = {{gpsoff::SPEED_KMH, 7, 7}, {gpsoff::SPEED_UNIT, 2, 8}};
const Slot kGgaSlots[] PROGMEM = {{gpsoff::SATS, 3, 7}, {gpsoff::ALT, 7, 9}, {gpsoff::ALT_UNIT, 2, 10}};
const Slot kGsaSlots[] PROGMEM = {{gpsoff::FIX, 2, 2}, {gpsoff::PDOP, 6, 15}, {gpsoff::HDOP, 6, 16},
                                  {gpsoff::VDOP, 6, 17}};
const Slot kGllSlots[] PROGMEM = {{gpsoff::LAT, 11, 1}, {gpsoff::NS, 2, 2}, {gpsoff::LON, 12, 3},
                                  {gpsoff::EW, 2, 4}};

struct Kind {
  const Slot* slots;
  uint8_t n;
  uint8_t bit;       // record mask bit (0: not part of the epoch record's mask)
  uint8_t at;        // arrival stamp offset (0: none)
  int8_t time_field; // NMEA field with the fix time (-1: untimed)
};

bool kind_of(const char* type, Kind* k) {
  if (!strcmp(type, "RMC")) *k = {kRmcSlots, 9, kRmc, gpsoff::AT_RMC, 1};
  else if (!strcmp(type, "VTG")) *k = {kVtgSlots, 2, kVtg, gpsoff::AT_VTG, -1};
  else if (!strcmp(type, "GGA")) *k = {kGgaSlots, 3, kGga, gpsoff::AT_GGA, 1};
  else if (!strcmp(type, "GSA")) *k = {kGsaSlots, 4, kGsa, gpsoff::AT_GSA, -1};
  else if (!strcmp(type, "GLL")) *k = {kGllSlots, 4, 0, 0, 5};
  else return false;  // GSV and other types: valid sentences without fields in gps_dados
  return true;
}

void store(uint32_t mpu_addr) {
  // GPS_ADR_SRAM: 5 bytes = the MPU record address as 5 upper-case hex digits (no terminator).
  static const char kHex[] = "0123456789ABCDEF";
  for (uint8_t i = 0; i < 5; ++i) g_rec[gpsoff::MPU_ADDR + i] = uint8_t(kHex[(mpu_addr >> (4 * (4 - i))) & 0xF]);
  const uint32_t addr = kGpsAreaStart + uint32_t(g_next_slot) * kGpsRecordBytes;
  sram::write(addr, g_rec, kGpsRecordBytes);
  g_next_slot = uint16_t((g_next_slot + 1) % kGpsRecords);
  ++stats.records;
}

// Ends the open epoch: a timed one is kept (and stored while recording), an untimed one
// (only VTG/GSA, no fix time to tie them to) is dropped and counted.
void close_epoch(uint32_t mpu_addr) {
  if (!g_open) return;
  g_open = false;
  g_worked = true;
  if (!g_timed) {
    ++stats.orphans;
    return;
  }
  if ((g_rec[gpsoff::MASK] & (kRmc | kVtg | kGga | kGsa)) != (kRmc | kVtg | kGga | kGsa)) ++stats.incomplete;
  if (g_recording) store(mpu_addr);
  memcpy(g_last, g_rec, sizeof g_rec);
  leds::gps_epoch(g_last[gpsoff::STATUS] == 'A');
}

void open_epoch(uint32_t now_ms) {
  memset(g_rec, 0, sizeof g_rec);
  g_open = true;
  g_timed = false;
  g_time[0] = '\0';
  // The PPS edge marks the start of the second whose fix these sentences report; it precedes
  // the burst by the receiver's latency (< 1 s).
  if (g_pps_pending && now_ms - g_pps_ms < 1000) {
    g_rec[gpsoff::MASK] |= kPps;
    put24(gpsoff::PPS_SAMPLE, g_pps_sample);
    g_rec[gpsoff::PPS_US] = uint8_t(g_pps_offset_us);
    g_rec[gpsoff::PPS_US + 1] = uint8_t(g_pps_offset_us >> 8);
  }
  g_pps_pending = false;
}

bool apply(const char* type, uint32_t mpu_addr, uint32_t now_ms) {
  Kind k;
  if (!kind_of(type, &k)) return true;
  Slot s;
  for (uint8_t i = 0; i < k.n; ++i) {
    memcpy_P(&s, &k.slots[i], sizeof s);
    if (!fits(s.size, s.field)) return false;  // a too-long field rejects the whole sentence
  }
  const char* t = k.time_field >= 0 ? field(uint8_t(k.time_field)) : "";
  const bool timed = k.time_field >= 0 && t[0] != '\0';
  if (g_open) {
    // A different fix time, or a second sentence of a type the epoch already has, starts a
    // new epoch: a record never mixes two.
    const bool other_time = timed && g_timed && strcmp(t, g_time) != 0;
    const bool repeat = k.bit && (g_rec[gpsoff::MASK] & k.bit);
    if (other_time || repeat) close_epoch(mpu_addr);
  }
  if (!g_open) open_epoch(now_ms);
  if (timed && !g_timed) {
    g_timed = true;
    strncpy(g_time, t, sizeof g_time - 1);
    g_time[sizeof g_time - 1] = '\0';
  }
  for (uint8_t i = 0; i < k.n; ++i) {
    memcpy_P(&s, &k.slots[i], sizeof s);
    put(s.off, s.size, s.field);
  }
  if (k.bit) {
    g_rec[gpsoff::MASK] |= k.bit;
    put24(k.at, g_apply_dollar);
  }
  if ((g_rec[gpsoff::MASK] & (kRmc | kVtg | kGga | kGsa)) == (kRmc | kVtg | kGga | kGsa)) close_epoch(mpu_addr);
  return true;
}

void finish_sentence(char* line, uint32_t dollar, uint32_t mpu_addr, uint32_t now_ms) {
  g_worked = true;
  g_apply_dollar = dollar;
  char* star = strchr(line, '*');
  if (!star || star[1] == '\0' || star[2] == '\0' || star[3] != '\0') {
    ++stats.sentences_bad;
    return;
  }
  const int8_t h1 = hex_value(star[1]), h2 = hex_value(star[2]);
  uint8_t sum = 0;
  for (const char* p = line; p < star; ++p) sum ^= uint8_t(*p);
  if (h1 < 0 || h2 < 0 || sum != uint8_t((h1 << 4) | h2)) {
    ++stats.sentences_bad;
    return;
  }
  *star = '\0';
  split(line);
  const char* id = field(0);  // e.g. "GPRMC", "GNGGA"
  if (strlen(id) != 5 || !apply(id + 2, mpu_addr, now_ms)) {
    ++stats.sentences_bad;
    return;
  }
  ++stats.sentences_ok;
}

}  // namespace

void begin() {
  Serial3.begin(9600);
  memset(g_rec, 0, sizeof g_rec);
  memset(g_last, 0, sizeof g_last);
}

bool poll(uint32_t mpu_addr, uint32_t sample, uint32_t edges, bool echo, bool defer) {
  const uint32_t now = millis();
  g_worked = false;
  if (g_has_pending && !defer) {
    g_has_pending = false;
    finish_sentence(g_pending, g_pending_dollar, mpu_addr, now);
  }
  if (g_pps) {
    noInterrupts();
    const uint32_t e = g_pps_edges, us = g_pps_us;
    g_pps = false;
    interrupts();
    // The sample whose data-ready edge preceded the PPS: `sample` belongs to edge `edges`.
    g_pps_sample = sample - (edges - e);
    g_pps_offset_us = us > 65535 ? 65535 : uint16_t(us);
    g_pps_ms = now;
    g_pps_pending = g_recording;
    if (g_recording) ++stats.pps_edges;
  }
  if (g_open && !g_in_sentence && !g_has_pending && !defer && now - g_last_byte_ms > kBurstGapMs)
    close_epoch(mpu_addr);
  // Bounded: at most one receive ring (64 bytes) per call.
  for (uint8_t budget = 0; budget < 64 && Serial3.available() > 0; ++budget) {
    const int v = Serial3.read();
    if (v < 0) break;
    g_last_byte_ms = now;
    const char c = char(v);
    if (echo) console::out.write(uint8_t(c));
    if (c == '$') {
      if (g_in_sentence) ++stats.sentences_bad;  // previous one never ended
      g_in_sentence = true;
      g_discard = false;
      g_len = 0;
      g_dollar_sample = sample;
      continue;
    }
    if (!g_in_sentence) continue;  // noise between sentences
    if (c == '\r') continue;
    if (c == '\n') {
      g_in_sentence = false;
      g_line[g_len] = '\0';
      if (g_discard) {
        ++stats.sentences_bad;
      } else if (defer && !g_has_pending) {
        memcpy(g_pending, g_line, g_len + 1u);
        g_pending_dollar = g_dollar_sample;
        g_has_pending = true;
      } else {
        if (g_has_pending) {  // two in one sample (only garbage is that short): keep the order
          g_has_pending = false;
          finish_sentence(g_pending, g_pending_dollar, mpu_addr, now);
        }
        finish_sentence(g_line, g_dollar_sample, mpu_addr, now);
      }
      continue;
    }
    if (uint8_t(c) < 0x20 || uint8_t(c) > 0x7E || g_len >= kMaxSentence) {
      g_discard = true;
      continue;
    }
    g_line[g_len++] = c;
  }
  return g_worked;
}

void begin_recording() {
  g_has_pending = false;
  g_open = false;  // an epoch begun before 'S' has no sample stamps: not stored
  g_recording = true;
  g_next_slot = 0;
  stats.records = stats.incomplete = stats.orphans = stats.pps_edges = 0;
  g_pps = g_pps_pending = false;
  pinMode(kPinGpsPps, INPUT);
  attachInterrupt(digitalPinToInterrupt(kPinGpsPps), on_pps, RISING);
}
void end_recording(uint32_t mpu_addr) {
  detachInterrupt(digitalPinToInterrupt(kPinGpsPps));
  if (g_has_pending) {
    g_has_pending = false;
    finish_sentence(g_pending, g_pending_dollar, mpu_addr, millis());
  }
  close_epoch(mpu_addr);
  g_recording = false;
}
uint32_t next_record_addr() { return kGpsAreaStart + uint32_t(g_next_slot) * kGpsRecordBytes; }
uint32_t last_record_addr() {
  if (stats.records == 0) return kGpsAreaStart;
  const uint16_t last = uint16_t((g_next_slot + kGpsRecords - 1) % kGpsRecords);
  return kGpsAreaStart + uint32_t(last) * kGpsRecordBytes;
}

const char* date_ddmmyy() { return reinterpret_cast<const char*>(&g_last[gpsoff::DATE]); }
const char* time_hhmmss() { return reinterpret_cast<const char*>(&g_last[gpsoff::TIME]); }

char fix_char() {
  const char s = char(g_last[gpsoff::STATUS]);
  if (s == '\0') return '-';
  if (s != 'A') return 'V';
  const char f = char(g_last[gpsoff::FIX]);
  if (f == '1') return 'V';
  return f ? f : 'A';
}

void print_current() {
  console::begin_line('I');
  console::out.print(F("gps status="));
  console::out.print(reinterpret_cast<const char*>(&g_last[gpsoff::STATUS]));
  console::out.print(F(" time="));
  console::out.print(time_hhmmss());
  console::out.print(F(" date="));
  console::out.print(date_ddmmyy());
  console::out.print(F(" lat="));
  console::out.print(reinterpret_cast<const char*>(&g_last[gpsoff::LAT]));
  console::out.print(reinterpret_cast<const char*>(&g_last[gpsoff::NS]));
  console::out.print(F(" lon="));
  console::out.print(reinterpret_cast<const char*>(&g_last[gpsoff::LON]));
  console::out.print(reinterpret_cast<const char*>(&g_last[gpsoff::EW]));
  console::out.print(F(" kn="));
  console::out.print(reinterpret_cast<const char*>(&g_last[gpsoff::SPEED_KN]));
  console::out.print(F(" sats="));
  console::out.print(reinterpret_cast<const char*>(&g_last[gpsoff::SATS]));
  console::out.print(F(" ok="));
  console::out.print(stats.sentences_ok);
  console::out.print(F(" bad="));
  console::out.println(stats.sentences_bad);
}

}  // namespace gps
