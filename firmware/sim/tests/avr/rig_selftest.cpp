// SPDX-License-Identifier: GPL-3.0-or-later
// Rig self-test program (runs on the simulated ATmega2560, not on the car). Each block prints one
// line "<tag> key=value ..." that tests/test_rig_selftest.cpp checks against the datasheets.
#include <Arduino.h>
#include <SPI.h>
#include <Wire.h>
#include <avr/interrupt.h>
#include <avr/sleep.h>

namespace {

const uint8_t mpu = 0x68, ak = 0x0C;
const uint8_t sram_cs[2] = {49, 48};
volatile uint16_t int_count = 0;

void on_int() { ++int_count; }

void hex(const uint8_t* p, uint8_t n) {
  for (uint8_t i = 0; i < n; ++i) {
    if (p[i] < 16) Serial.print('0');
    Serial.print(p[i], HEX);
  }
}

uint8_t reg_write(uint8_t dev, uint8_t reg, uint8_t v) {
  Wire.beginTransmission(dev);
  Wire.write(reg);
  Wire.write(v);
  return Wire.endTransmission();
}

uint8_t reg_read(uint8_t dev, uint8_t reg, uint8_t* out, uint8_t n) {
  Wire.beginTransmission(dev);
  Wire.write(reg);
  if (Wire.endTransmission(false) != 0) return 0;  // repeated START follows
  const uint8_t got = Wire.requestFrom(dev, n);
  for (uint8_t i = 0; i < got; ++i) out[i] = Wire.read();
  return got;
}

void scan(const char* tag) {
  Serial.print(tag);
  for (uint8_t a = 1; a < 127; ++a) {
    Wire.beginTransmission(a);
    if (Wire.endTransmission() == 0) {
      Serial.print(' ');
      if (a < 16) Serial.print('0');
      Serial.print(a, HEX);
    }
  }
  Serial.println();
}

void test_mpu() {
  uint8_t who = 0;
  reg_read(mpu, 0x75, &who, 1);
  uint8_t st[6];
  reg_read(mpu, 0x00, st, 3);
  reg_read(mpu, 0x0D, st + 3, 3);
  Serial.print(F("mpu who="));
  hex(&who, 1);
  Serial.print(F(" st="));
  hex(st, 6);
  Serial.println();
  // Operation configuration: 100 Hz, DLPF 3, +-2000 dps, +-8 g, latched data-ready on INT.
  reg_write(mpu, 0x6B, 0x01);
  reg_write(mpu, 0x19, 9);
  reg_write(mpu, 0x1A, 3);
  reg_write(mpu, 0x1B, 0x18);
  reg_write(mpu, 0x1C, 0x10);
  reg_write(mpu, 0x37, 0x22);
  reg_write(mpu, 0x38, 0x01);
  uint8_t status;
  reg_read(mpu, 0x3A, &status, 1);  // clear anything pending
  attachInterrupt(digitalPinToInterrupt(2), on_int, RISING);
  uint16_t handled = int_count, reads = 0, bad = 0;
  uint8_t d[14];
  const uint32_t t0 = millis();
  set_sleep_mode(SLEEP_MODE_IDLE);
  while (millis() - t0 < 1000) {
    cli();
    if (int_count == handled) {
      sleep_enable();
      sei();
      sleep_cpu();  // executes before any pending interrupt: no lost wake-up
      sleep_disable();
      continue;
    }
    handled = int_count;
    sei();
    if (reg_read(mpu, 0x3A, &status, 1) != 1 || (status & 1) == 0) ++bad;
    if (reg_read(mpu, 0x3B, d, 14) != 14) ++bad;
    ++reads;
  }
  detachInterrupt(digitalPinToInterrupt(2));
  Serial.print(F("int count="));
  Serial.print(reads);
  Serial.print(F(" bad="));
  Serial.print(bad);
  Serial.print(F(" last="));
  hex(d, 14);
  Serial.println();
}

void test_ak() {
  reg_write(mpu, 0x37, 0x02);  // bypass on
  scan("scan bypass");
  uint8_t wia = 0, asa[3] = {0, 0, 0};
  reg_read(ak, 0x00, &wia, 1);
  reg_write(ak, 0x0A, 0x00);
  delay(1);
  reg_write(ak, 0x0A, 0x1F);  // fuse ROM access
  delay(1);
  reg_read(ak, 0x10, asa, 3);
  reg_write(ak, 0x0A, 0x00);
  delay(1);
  reg_write(ak, 0x0A, 0x16);  // 16-bit continuous mode 2
  delay(25);
  uint8_t d[8];
  reg_read(ak, 0x02, d, 8);
  Serial.print(F("ak wia="));
  hex(&wia, 1);
  Serial.print(F(" asa="));
  hex(asa, 3);
  Serial.print(F(" data="));
  hex(d, 8);
  Serial.println();
}

void sram_cmd(uint8_t chip, uint8_t op, uint32_t addr, uint8_t* buf, uint8_t n, bool read) {
  SPI.beginTransaction(SPISettings(8000000, MSBFIRST, SPI_MODE0));
  digitalWrite(sram_cs[chip], LOW);
  SPI.transfer(op);
  SPI.transfer(static_cast<uint8_t>(addr >> 16));
  SPI.transfer(static_cast<uint8_t>(addr >> 8));
  SPI.transfer(static_cast<uint8_t>(addr));
  for (uint8_t i = 0; i < n; ++i) {
    const uint8_t in = SPI.transfer(read ? 0x00 : buf[i]);
    if (read) buf[i] = in;
  }
  digitalWrite(sram_cs[chip], HIGH);
  SPI.endTransaction();
}

void test_sram() {
  for (uint8_t c = 0; c < 2; ++c) {
    pinMode(sram_cs[c], OUTPUT);
    digitalWrite(sram_cs[c], HIGH);
  }
  SPI.begin();
  for (uint8_t c = 0; c < 2; ++c) {
    SPI.beginTransaction(SPISettings(8000000, MSBFIRST, SPI_MODE0));
    digitalWrite(sram_cs[c], LOW);
    SPI.transfer(0x05);
    const uint8_t mode = SPI.transfer(0x00);
    digitalWrite(sram_cs[c], HIGH);
    SPI.endTransaction();
    uint8_t w[8], r[8];
    for (uint8_t i = 0; i < 8; ++i) w[i] = static_cast<uint8_t>(0x10 * (c + 1) + i);
    sram_cmd(c, 0x02, 0x1FFFC, w, 8, false);  // sequential: wraps to 0x00000 after 4 bytes
    sram_cmd(c, 0x03, 0x1FFFC, r, 8, true);
    Serial.print(F("sram chip="));
    Serial.print(c);
    Serial.print(F(" mode="));
    hex(&mode, 1);
    Serial.print(F(" read="));
    hex(r, 8);
    Serial.println();
  }
}

void test_eeprom() {
  // 16 bytes at 0x007C: 4 fill the end of page 0x0000..0x007F, 12 wrap to 0x0000 (page write).
  Wire.beginTransmission(0x50);
  Wire.write(0x00);
  Wire.write(0x7C);
  for (uint8_t i = 0; i < 16; ++i) Wire.write(static_cast<uint8_t>(0xC0 + i));
  const uint8_t wr = Wire.endTransmission();
  const uint32_t t0 = micros();
  uint16_t polls = 0;
  for (;;) {  // acknowledge polling (datasheet 7.0)
    Wire.beginTransmission(0x50);
    if (Wire.endTransmission() == 0) break;
    ++polls;
    if (polls > 1000) break;
  }
  const uint32_t busy_us = micros() - t0;
  uint8_t r[8];
  Wire.beginTransmission(0x50);
  Wire.write(0x00);
  Wire.write(0x7C);
  Wire.endTransmission(false);
  Wire.requestFrom(static_cast<uint8_t>(0x50), static_cast<uint8_t>(8));  // sequential read
  for (uint8_t i = 0; i < 8; ++i) r[i] = Wire.read();
  // Block 1 of chip 1 (0x55).
  Wire.beginTransmission(0x55);
  Wire.write(0x12);
  Wire.write(0x34);
  Wire.write(0x5A);
  const uint8_t wr2 = Wire.endTransmission();
  Serial.print(F("eeprom wr="));
  Serial.print(wr);
  Serial.print(F(" polls="));
  Serial.print(polls);
  Serial.print(F(" busy_us="));
  Serial.print(busy_us);
  Serial.print(F(" read="));
  hex(r, 8);
  Serial.print(F(" wr2="));
  Serial.print(wr2);
  Serial.println();
}

char line[64];
uint8_t line_len = 0;
char gps[96];
uint8_t gps_len = 0;

}  // namespace

void setup() {
  Serial.begin(115200);
  Serial3.begin(9600);
  Wire.begin();
  Wire.setClock(400000);
  Wire.setWireTimeout(25000, true);
  Serial.println(F("selftest begin"));
  scan("scan");
  test_mpu();
  test_ak();
  test_sram();
  test_eeprom();
  Serial.println(F("ready"));
}

void loop() {
  while (Serial3.available() > 0) {
    const char c = static_cast<char>(Serial3.read());
    if (c == '\n') {
      gps[gps_len] = 0;
      Serial.print(F("gps "));
      Serial.println(gps);
      gps_len = 0;
    } else if (c != '\r' && gps_len < sizeof gps - 1) {
      gps[gps_len++] = c;
    }
  }
  while (Serial.available() > 0) {
    const char c = static_cast<char>(Serial.read());
    if (c != '\n') {
      if (line_len < sizeof line - 1) line[line_len++] = c;
      continue;
    }
    line[line_len] = 0;
    line_len = 0;
    if (strcmp(line, "adc") == 0) {
      Serial.print(F("adc a0="));
      Serial.println(analogRead(A0));
    } else if (strcmp(line, "end") == 0) {
      Serial.println(F("#[end]#"));
    } else {
      Serial.print(F("echo "));
      Serial.println(line);
    }
  }
}
