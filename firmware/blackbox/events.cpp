#include "events.h"

#include <avr/eeprom.h>
#include <string.h>

namespace events {

DeviceRecord device;

namespace {

constexpr uint16_t kEntries = kDeviceEeprom + 32;
static_assert(sizeof(DeviceRecord) <= 32, "device record slot");
static_assert(kDeviceEeprom >= 0x10C, "after the factory record");
static_assert(sizeof(EventEntry) == 38, "README: 38-byte entries");

void* entry_addr(uint8_t slot) { return reinterpret_cast<void*>(kEntries + uint16_t(slot) * sizeof(EventEntry)); }
void save_device() { eeprom_update_block(&device, reinterpret_cast<void*>(kDeviceEeprom), sizeof device); }
bool is_free(const EventEntry& e) { return e.number == 0 || e.number == 0xFFFFFFFFUL; }

}  // namespace

void begin() {
  eeprom_read_block(&device, reinterpret_cast<const void*>(kDeviceEeprom), sizeof device);
  if (device.magic != kDeviceMagic) {
    const uint32_t serial = device.serial;  // a programmer may have written only the serial
    memset(&device, 0, sizeof device);
    device.magic = kDeviceMagic;
    device.serial = serial;
    save_device();
    EventEntry e;
    memset(&e, 0, sizeof e);
    for (uint8_t i = 0; i < kEventSlots; ++i) eeprom_update_block(&e, entry_addr(i), sizeof e);
  }
}

bool read_entry(uint8_t slot, EventEntry* e) {
  eeprom_read_block(e, entry_addr(slot), sizeof *e);
  return !is_free(*e);
}

uint32_t record(EventEntry* e, uint8_t* slot_out) {
  e->number = ++device.event_counter;
  save_device();
  // A free slot, else the oldest unlocked one; locked entries are never reused.
  uint8_t slot = 0xFF;
  uint32_t oldest = 0xFFFFFFFFUL;
  EventEntry x;
  for (uint8_t i = 0; i < kEventSlots; ++i) {
    if (!read_entry(i, &x)) {
      slot = i;
      break;
    }
    if (x.lock_reason == kNotLocked && x.number < oldest) {
      oldest = x.number;
      slot = i;
    }
  }
  if (slot != 0xFF) eeprom_update_block(e, entry_addr(slot), sizeof *e);
  *slot_out = slot;
  return e->number;
}

void set_copy(uint32_t number, bool locked) {
  device.copy_event = number;
  device.copy_locked = locked ? 1 : 0;
  save_device();
}

}  // namespace events
