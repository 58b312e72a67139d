// Device identity and the event table in the internal EEPROM (bbx v2, README "Events and
// locking"). Layout from kDeviceEeprom (after the 268-byte factory record at 0):
//   DeviceRecord (magic "BX", serial, event counter, which event the 24AA1025 copy holds and
//   whether it is locked), then kEventSlots EventEntry records.
// An event whose severity reaches the lock criterion is locked: its entry is never reused and the
// 24AA1025 copy holding it is never overwritten by a later event.
#pragma once
#include <stdint.h>

namespace events {

constexpr uint16_t kDeviceEeprom = 0x200;
constexpr uint16_t kDeviceMagic = 0x5842;  // "BX"
constexpr uint8_t kEventSlots = 8;
// Lock criterion: delta-V over 150 ms >= 25 km/h (UN R160 locks a frontal event above 25 km/h;
// applied here to any direction, the box has no airbag to tell a deployment), or a rollover
// (a curtain-airbag deployment event in Part 563.9 terms).
constexpr uint16_t kLockDeltaVx10 = 250;
// Part 563.5 trigger threshold (8 km/h within 150 ms): below it an event is marked "minor".
constexpr uint16_t kPart563DeltaVx10 = 80;

enum LockReason : uint8_t { kNotLocked = 0, kLockDeltaV = 1, kLockRollover = 2 };
enum TriggerSource : uint8_t { kSrcNone = 0, kSrcThreshold = 1, kSrcRollover = 2 };

struct DeviceRecord {
  uint16_t magic;          // kDeviceMagic once initialised (0xFFFF erased)
  uint32_t serial;         // programmed at manufacture; 0xFFFFFFFF = not programmed
  uint32_t event_counter;  // events since manufacture (never reset)
  uint32_t copy_event;     // event number held in the 24AA1025 copy (0: none / not an event)
  uint8_t copy_locked;     // 1: that copy is locked
};

struct EventEntry {
  uint32_t number;         // 0 or 0xFFFFFFFF: free slot
  uint8_t source;          // TriggerSource
  uint8_t lock_reason;     // LockReason (kNotLocked: reusable)
  uint16_t delta_v_x10;    // max |delta-V| over 150 ms, km/h x10 (lower bound if clipped)
  int16_t tilt_deg;        // peak tilt from the power-on attitude
  uint16_t clipped;        // samples with an accel axis at full scale
  uint32_t samples;        // samples written in that acquisition
  uint32_t trigger_index;  // sample number of the trigger
  char date[7];            // GPS ddmmyy of the last epoch before the trigger ("" none)
  char time[11];           // GPS hhmmss.ss
};

extern DeviceRecord device;

void begin();  // reads the device record; initialises an erased one (serial unprogrammed)
// Stores a new event; returns its number and fills *slot_out (0xFF: table full of locked events).
uint32_t record(EventEntry* e, uint8_t* slot_out);
bool read_entry(uint8_t slot, EventEntry* e);  // false: free slot
void set_copy(uint32_t number, bool locked);   // the 24AA1025 copy now holds this event

}  // namespace events
