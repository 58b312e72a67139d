#include "twi_bus.h"

#include <Arduino.h>
#include <avr/interrupt.h>
#include <util/twi.h>

#include "power.h"

namespace twi {

Stats stats = {0, 0};

namespace {

volatile uint8_t g_addr;
const uint8_t* volatile g_w1;
volatile uint8_t g_w1n;
const uint8_t* volatile g_w2;
volatile uint8_t g_w2n;
uint8_t* volatile g_r;
volatile uint8_t g_rn;
volatile uint8_t g_ri;
volatile bool g_reading;
volatile bool g_data_sent;  // a data byte (not only SLA+W) went out in this write phase
volatile bool g_done;
volatile Status g_status;

constexpr uint8_t kRun = _BV(TWEN) | _BV(TWIE) | _BV(TWINT);

inline void finish_with_stop(Status s) {
  TWCR = _BV(TWEN) | _BV(TWINT) | _BV(TWSTO);  // STOP; TWIE off: nothing more to do
  g_status = s;
  g_done = true;
}

void hardware_init(uint32_t scl_hz) {
  TWCR = 0;
  TWSR = 0;  // prescaler 1
  TWBR = static_cast<uint8_t>(((F_CPU / scl_hz) - 16) / 2);
  TWCR = _BV(TWEN);
}

uint32_t g_scl_hz = 400000UL;

}  // namespace

void begin(uint32_t scl_hz) {
  g_scl_hz = scl_hz;
  // Internal pull-ups help a bare bus; the module carries its own resistors.
  digitalWrite(SDA, HIGH);
  digitalWrite(SCL, HIGH);
  hardware_init(scl_hz);
}

Status transfer(uint8_t addr7, const uint8_t* w1, uint8_t w1n, const uint8_t* w2, uint8_t w2n,
                uint8_t* r, uint8_t rn) {
  // A previous STOP may still be on the wire (a few microseconds).
  for (uint16_t i = 0; (TWCR & _BV(TWSTO)) && i < 2000; ++i) {
  }
  if (TWCR & _BV(TWSTO)) hardware_init(g_scl_hz);

  g_addr = addr7;
  g_w1 = w1;
  g_w1n = w1n;
  g_w2 = w2;
  g_w2n = w2n;
  g_r = r;
  g_rn = rn;
  g_ri = 0;
  g_reading = (w1n == 0 && w2n == 0 && rn > 0);
  g_done = false;
  g_data_sent = false;
  g_status = Status::timeout;

  // Budget: 9 bit times per byte plus START/STOP, at the configured clock, times 4, plus 2 ms
  // for clock stretching and scheduling.
  const uint16_t bytes = uint16_t(w1n) + w2n + rn + 2;
  const uint32_t budget_us = (uint32_t(bytes) * 9UL * 1000000UL / g_scl_hz) * 4UL + 2000UL;
  const uint32_t t0 = micros();

  TWCR = _BV(TWEN) | _BV(TWIE) | _BV(TWINT) | _BV(TWSTA);
  while (true) {
    if (power::sleep_until_set(&g_done)) break;
    if (micros() - t0 > budget_us) break;
  }
  if (!g_done) {
    // Hung transfer: reset the unit so SDA/SCL are released, report, never block.
    cli();
    TWCR = 0;
    g_done = true;
    sei();
    hardware_init(g_scl_hz);
    ++stats.timeouts;
    ++stats.transfers_failed;
    return Status::timeout;
  }
  const Status s = g_status;
  // A probe's address NACK is its answer (absent device, EEPROM busy), not a bus failure.
  if (s != Status::ok && !(bytes == 2 && s == Status::nack_address)) ++stats.transfers_failed;
  return s;
}

const char* status_name(Status s) {
  switch (s) {
    case Status::ok: return "ok";
    case Status::nack_address: return "no ACK to address";
    case Status::nack_data: return "no ACK to data";
    case Status::arbitration: return "arbitration lost";
    case Status::bus_error: return "bus error";
    case Status::timeout: return "timeout";
  }
  return "?";
}

}  // namespace twi

using twi::Status;

ISR(TWI_vect) {
  using namespace twi;
  switch (TW_STATUS) {
    case TW_START:
    case TW_REP_START:
      TWDR = static_cast<uint8_t>((g_addr << 1) | (g_reading ? 1 : 0));
      TWCR = kRun;
      break;

    // simavr 1.6 reports 0x28 after SLA+W where real silicon reports 0x18: handle both alike.
    case TW_MT_SLA_ACK:
    case TW_MT_DATA_ACK:
      if (g_w1n > 0) {
        g_data_sent = true;
        TWDR = *g_w1;
        g_w1 = g_w1 + 1;
        g_w1n = g_w1n - 1;
        TWCR = kRun;
      } else if (g_w2n > 0) {
        g_data_sent = true;
        TWDR = *g_w2;
        g_w2 = g_w2 + 1;
        g_w2n = g_w2n - 1;
        TWCR = kRun;
      } else if (g_rn > 0) {
        g_reading = true;
        TWCR = kRun | _BV(TWSTA);  // repeated START
      } else {
        finish_with_stop(Status::ok);
      }
      break;

    case TW_MT_SLA_NACK:
    case TW_MR_SLA_NACK:
      finish_with_stop(Status::nack_address);
      break;

    // simavr reports a NACKed SLA+W as 0x30 (its 0x28-for-0x18 bug, mirrored): what was NACKed
    // is decided by what was sent, not by the status code.
    case TW_MT_DATA_NACK:
      finish_with_stop(g_data_sent ? Status::nack_data : Status::nack_address);
      break;

    case TW_MT_ARB_LOST:  // == TW_MR_ARB_LOST
      TWCR = _BV(TWEN) | _BV(TWINT);
      g_status = Status::arbitration;
      g_done = true;
      break;

    case TW_MR_SLA_ACK:
      TWCR = (g_rn > 1) ? (kRun | _BV(TWEA)) : kRun;
      break;

    case TW_MR_DATA_ACK:
      g_r[g_ri] = TWDR;
      g_ri = g_ri + 1;
      TWCR = (g_ri + 1 < g_rn) ? (kRun | _BV(TWEA)) : kRun;
      break;

    case TW_MR_DATA_NACK:
      g_r[g_ri] = TWDR;
      g_ri = g_ri + 1;
      finish_with_stop(Status::ok);
      break;

    case TW_BUS_ERROR:
    default:
      finish_with_stop(Status::bus_error);
      break;
  }
}
