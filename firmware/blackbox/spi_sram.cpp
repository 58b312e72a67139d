#include "spi_sram.h"

#include <Arduino.h>
#include <SPI.h>

#include "defs.h"
#include "power.h"

namespace sram {

namespace {

constexpr uint8_t kRead = 0x03, kWrite = 0x02, kRdmr = 0x05, kWrmr = 0x01, kModeSeq = 0x40;
const SPISettings kSpi(8000000UL, MSBFIRST, SPI_MODE0);  // 23LC1024: up to 20 MHz

// Chip selects on port L (PL0 = D49, PL1 = D48): direct port writes keep a sample's SPI work short.
inline void select(uint8_t chip) { PORTL &= uint8_t(~(chip == 0 ? _BV(PL0) : _BV(PL1))); }
inline void deselect() { PORTL |= _BV(PL0) | _BV(PL1); }

// Interrupt-driven byte loop: the CPU sleeps while each byte shifts (SPIE). On the board a byte
// takes 1 us at 8 MHz; simavr 1.6 takes about 100 us per SPI byte, which a polled loop would
// spend awake.
const uint8_t* volatile g_tx;
uint8_t* volatile g_rx;
volatile uint16_t g_left;
volatile bool g_done = true;

void xfer(const uint8_t* tx, uint8_t* rx, uint16_t n) {
  if (n == 0) return;
  g_tx = tx ? tx + 1 : nullptr;
  g_rx = rx;
  g_left = n;
  g_done = false;
  SPCR |= _BV(SPIE);
  SPDR = tx ? tx[0] : 0xFF;
  const uint32_t t0 = micros();
  while (!power::sleep_until_set(&g_done)) {
    if (micros() - t0 > 20000UL + 200UL * n) break;  // SPI cannot stall; guard anyway
  }
  SPCR &= uint8_t(~_BV(SPIE));
  g_done = true;
}

void start(uint8_t cmd, uint32_t addr) {
  const uint8_t chip = addr >= kSramChipBytes ? 1 : 0;
  const uint32_t a = addr - (chip ? kSramChipBytes : 0);
  const uint8_t hdr[4] = {cmd, uint8_t(a >> 16), uint8_t(a >> 8), uint8_t(a)};
  select(chip);
  xfer(hdr, nullptr, 4);
}

// Largest run from addr that stays inside one chip.
uint16_t run_len(uint32_t addr, uint16_t n) {
  const uint32_t end = addr < kSramChipBytes ? kSramChipBytes : 2 * kSramChipBytes;
  return (addr + n > end) ? uint16_t(end - addr) : n;
}

}  // namespace

uint8_t begin() {
  pinMode(kPinSpiSs, OUTPUT);  // SS must be an output for SPI master mode
  digitalWrite(kPinSramCs0, HIGH);
  digitalWrite(kPinSramCs1, HIGH);
  pinMode(kPinSramCs0, OUTPUT);
  pinMode(kPinSramCs1, OUTPUT);
  SPI.begin();
  uint8_t ok = 0;
  for (uint8_t chip = 0; chip < 2; ++chip) {
    SPI.beginTransaction(kSpi);
    select(chip);
    SPI.transfer(kWrmr);
    SPI.transfer(kModeSeq);
    deselect();
    select(chip);
    SPI.transfer(kRdmr);
    const uint8_t m = SPI.transfer(0xFF);
    deselect();
    SPI.endTransaction();
    if (m == kModeSeq) ok |= uint8_t(1 << chip);
  }
  return ok;
}

void write(uint32_t addr, const uint8_t* buf, uint16_t n) {
  while (n > 0) {
    const uint16_t k = run_len(addr, n);
    SPI.beginTransaction(kSpi);
    start(kWrite, addr);
    xfer(buf, nullptr, k);
    deselect();
    SPI.endTransaction();
    addr += k;
    buf += k;
    n -= k;
  }
}

void read(uint32_t addr, uint8_t* buf, uint16_t n) {
  while (n > 0) {
    const uint16_t k = run_len(addr, n);
    SPI.beginTransaction(kSpi);
    start(kRead, addr);
    xfer(nullptr, buf, k);
    deselect();
    SPI.endTransaction();
    addr += k;
    buf += k;
    n -= k;
  }
}

void fill(uint32_t addr, uint8_t value, uint32_t n) {
  uint8_t block[32];
  for (uint8_t i = 0; i < sizeof block; ++i) block[i] = value;
  while (n > 0) {
    const uint16_t k = n > sizeof block ? sizeof block : uint16_t(n);
    write(addr, block, k);
    addr += k;
    n -= k;
  }
}

}  // namespace sram

ISR(SPI_STC_vect) {
  using namespace sram;
  const uint8_t in = SPDR;
  if (g_rx) {
    *g_rx = in;
    g_rx = g_rx + 1;
  }
  if (--g_left) {
    if (g_tx) {
      SPDR = *g_tx;
      g_tx = g_tx + 1;
    } else {
      SPDR = 0xFF;
    }
  } else {
    g_done = true;
  }
}
