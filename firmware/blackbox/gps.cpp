#include "gps.h"

#include <Arduino.h>
#include <string.h>

#include "console.h"
#include "defs.h"
#include "spi_sram.h"

namespace gps {

Stats stats = {0, 0, 0};

namespace {

constexpr uint8_t kMaxSentence = 100;  // NMEA 0183 limits a sentence to 82 characters
char g_line[kMaxSentence + 1];
uint8_t g_len = 0;
bool g_in_sentence = false;
bool g_discard = false;

uint8_t g_data[kGpsRecordBytes];  // gps_dados working copy
bool g_recording = false;
uint16_t g_next_slot = 0;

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

// Copies field i into slot [off, off+size) as a NUL-terminated string; false if it does not fit.
bool put(uint8_t off, uint8_t size, uint8_t i) {
  const char* f = field(i);
  const size_t n = strlen(f);
  if (n + 1 > size) return false;
  memset(&g_data[off], 0, size);
  memcpy(&g_data[off], f, n);
  return true;
}

bool apply(const char* type) {
  bool ok = true;
  if (!strcmp(type, "RMC")) {
    // $xxRMC,time,status,lat,N/S,lon,E/W,speed_kn,course,date,...
    ok = put(gpsoff::TIME, 11, 1) && put(gpsoff::STATUS, 2, 2) && put(gpsoff::LAT, 11, 3) &&
         put(gpsoff::NS, 2, 4) && put(gpsoff::LON, 12, 5) && put(gpsoff::EW, 2, 6) &&
         put(gpsoff::SPEED_KN, 8, 7) && put(gpsoff::COURSE, 8, 8) && put(gpsoff::DATE, 7, 9);
  } else if (!strcmp(type, "VTG")) {
    // $xxVTG,course_t,T,course_m,M,speed_kn,N,speed_kmh,K,mode
    ok = put(gpsoff::SPEED_KMH, 7, 7) && put(gpsoff::SPEED_UNIT, 2, 8);
  } else if (!strcmp(type, "GGA")) {
    // $xxGGA,time,lat,N/S,lon,E/W,quality,sats,hdop,alt,M,...
    ok = put(gpsoff::SATS, 3, 7) && put(gpsoff::ALT, 7, 9) && put(gpsoff::ALT_UNIT, 2, 10);
  } else if (!strcmp(type, "GSA")) {
    // $xxGSA,mode,fix(1/2/3),sv x12,pdop,hdop,vdop
    ok = put(gpsoff::FIX, 2, 2) && put(gpsoff::PDOP, 6, 15) && put(gpsoff::HDOP, 6, 16) &&
         put(gpsoff::VDOP, 6, 17);
  } else if (!strcmp(type, "GLL")) {
    // $xxGLL,lat,N/S,lon,E/W,time,status: position fields only (time and status come from RMC)
    ok = put(gpsoff::LAT, 11, 1) && put(gpsoff::NS, 2, 2) && put(gpsoff::LON, 12, 3) &&
         put(gpsoff::EW, 2, 4);
  }
  // GSV and other types: valid sentences without fields in gps_dados.
  return ok;
}

void store_record(uint32_t mpu_addr) {
  // GPS_ADR_SRAM: 5 bytes = the MPU record address as 5 upper-case hex digits (no terminator).
  static const char kHex[] = "0123456789ABCDEF";
  for (uint8_t i = 0; i < 5; ++i) g_data[gpsoff::MPU_ADDR + i] = uint8_t(kHex[(mpu_addr >> (4 * (4 - i))) & 0xF]);
  const uint32_t addr = kGpsAreaStart + uint32_t(g_next_slot) * kGpsRecordBytes;
  sram::write(addr, g_data, kGpsRecordBytes);
  g_next_slot = uint16_t((g_next_slot + 1) % kGpsRecords);
  ++stats.records;
}

void finish_sentence(uint32_t mpu_addr) {
  g_line[g_len] = '\0';
  char* star = strchr(g_line, '*');
  if (!star || star[1] == '\0' || star[2] == '\0' || star[3] != '\0') {
    ++stats.sentences_bad;
    return;
  }
  const int8_t h1 = hex_value(star[1]), h2 = hex_value(star[2]);
  uint8_t sum = 0;
  for (const char* p = g_line; p < star; ++p) sum ^= uint8_t(*p);
  if (h1 < 0 || h2 < 0 || sum != uint8_t((h1 << 4) | h2)) {
    ++stats.sentences_bad;
    return;
  }
  *star = '\0';
  split(g_line);
  const char* id = field(0);  // e.g. "GPRMC", "GNGGA"
  if (strlen(id) != 5) {
    ++stats.sentences_bad;
    return;
  }
  if (!apply(id + 2)) {
    ++stats.sentences_bad;
    return;
  }
  ++stats.sentences_ok;
  if (g_recording && !strcmp(id + 2, "RMC")) store_record(mpu_addr);
}

}  // namespace

void begin() {
  Serial3.begin(9600);
  memset(g_data, 0, sizeof g_data);
}

void poll(uint32_t mpu_addr, bool echo) {
  // Bounded: at most one receive ring (64 bytes) per call.
  for (uint8_t budget = 0; budget < 64 && Serial3.available() > 0; ++budget) {
    const int v = Serial3.read();
    if (v < 0) break;
    const char c = char(v);
    if (echo) console::out.write(uint8_t(c));
    if (c == '$') {
      if (g_in_sentence) ++stats.sentences_bad;  // previous one never ended
      g_in_sentence = true;
      g_discard = false;
      g_len = 0;
      continue;
    }
    if (!g_in_sentence) continue;  // noise between sentences
    if (c == '\r') continue;
    if (c == '\n') {
      g_in_sentence = false;
      if (g_discard) ++stats.sentences_bad;
      else finish_sentence(mpu_addr);
      continue;
    }
    if (uint8_t(c) < 0x20 || uint8_t(c) > 0x7E || g_len >= kMaxSentence) {
      g_discard = true;
      continue;
    }
    g_line[g_len++] = c;
  }
}

void begin_recording() {
  g_recording = true;
  g_next_slot = 0;
  stats.records = 0;
}
void end_recording() { g_recording = false; }
uint32_t next_record_addr() { return kGpsAreaStart + uint32_t(g_next_slot) * kGpsRecordBytes; }
uint32_t last_record_addr() {
  if (stats.records == 0) return kGpsAreaStart;
  const uint16_t last = uint16_t((g_next_slot + kGpsRecords - 1) % kGpsRecords);
  return kGpsAreaStart + uint32_t(last) * kGpsRecordBytes;
}

const char* date_ddmmyy() { return reinterpret_cast<const char*>(&g_data[gpsoff::DATE]); }
const char* time_hhmmss() { return reinterpret_cast<const char*>(&g_data[gpsoff::TIME]); }
const uint8_t* current() { return g_data; }

void print_current() {
  console::begin_line('I');
  console::out.print(F("gps status="));
  console::out.print(reinterpret_cast<const char*>(&g_data[gpsoff::STATUS]));
  console::out.print(F(" time="));
  console::out.print(time_hhmmss());
  console::out.print(F(" date="));
  console::out.print(date_ddmmyy());
  console::out.print(F(" lat="));
  console::out.print(reinterpret_cast<const char*>(&g_data[gpsoff::LAT]));
  console::out.print(reinterpret_cast<const char*>(&g_data[gpsoff::NS]));
  console::out.print(F(" lon="));
  console::out.print(reinterpret_cast<const char*>(&g_data[gpsoff::LON]));
  console::out.print(reinterpret_cast<const char*>(&g_data[gpsoff::EW]));
  console::out.print(F(" kn="));
  console::out.print(reinterpret_cast<const char*>(&g_data[gpsoff::SPEED_KN]));
  console::out.print(F(" sats="));
  console::out.print(reinterpret_cast<const char*>(&g_data[gpsoff::SATS]));
  console::out.print(F(" ok="));
  console::out.print(stats.sentences_ok);
  console::out.print(F(" bad="));
  console::out.println(stats.sentences_bad);
}

}  // namespace gps
