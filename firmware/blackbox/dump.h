// The serial dump in docs/dump-format.md version 2: sections f, l, h, e, m, g, each record line with a
// CRC-16/CCITT-FALSE computed while it is printed and each section closed by its record count.
// Text formatting happens only here, never in the sampling loop.
#pragma once
#include <stdint.h>

#include "records.h"

namespace dump {

// Where the m/g/l bytes come from: the SPI SRAM (after an acquisition) or the 24AA1025 copy.
enum class Source : uint8_t { sram, ext_eeprom };

struct RingInfo {
  int32_t first_address;    // -1: no samples
  int32_t last_address;     // -1: no samples
  int32_t trigger_address;  // -1: no trigger
};

void version_line();
void end_marker();
// Section f from the internal EEPROM; returns false (and prints nothing) if no record is stored.
bool factory_section();
void poweron_section(const OpRecord& op);
void mpu_section(const OpRecord& op, Source src);
void gps_section(const OpRecord& op, Source src);
void health_section(const OpRecord& op);  // format 2: h
void events_section();                    // format 2: e (internal EEPROM event table)
// Whole dump: version, f (if stored), l, m, g, end marker.
void full(const OpRecord& op, Source src);

}  // namespace dump
