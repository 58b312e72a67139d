#include "modes.h"

#include <Arduino.h>
#include <avr/wdt.h>

#include "acquisition.h"
#include "console.h"
#include "defs.h"
#include "dump.h"
#include "ext_eeprom.h"
#include "factory.h"
#include "gps.h"
#include "lcd.h"
#include "leds.h"
#include "mpu9250.h"
#include "power.h"
#include "spi_sram.h"
#include "ui.h"

extern uint8_t _end;

namespace modes {

namespace {

using console::out;

const mpu::ImuConfig kTable32 = {kCalDlpf, kCalAccelFs, kCalGyroFs, kSampleRateDiv100Hz};

bool imu_up(const mpu::ImuConfig& cfg) {
  uint8_t who;
  twi::Status st;
  if (!mpu::who_am_i(&who, &st)) {
    console::begin_line('E');
    out.print(F("imu: no MPU-9250 at 0x68 ("));
    out.print(st == twi::Status::ok ? "unexpected WHO_AM_I" : twi::status_name(st));
    out.println(')');
    return false;
  }
  st = mpu::configure(cfg);
  if (st != twi::Status::ok) {
    console::begin_line('E');
    out.print(F("imu: configuration failed: "));
    out.println(twi::status_name(st));
    return false;
  }
  return true;
}

void print_cfg(const mpu::ImuConfig& c) {
  console::begin_line('I');
  out.print(F("config smplrt_div="));
  out.print(c.smplrt_div);
  out.print(F(" dlpf="));
  out.print(c.dlpf);
  out.print(F(" accel_fs="));
  out.print(c.accel_fs);
  out.print(F(" gyro_fs="));
  out.print(c.gyro_fs);
  out.print(F(" mag_cntl1=0x16 asa="));
  out.print(mpu::mag_state.asa[0]);
  out.print(' ');
  out.print(mpu::mag_state.asa[1]);
  out.print(' ');
  out.println(mpu::mag_state.asa[2]);
}

// Waits up to ms (sleeping), true as soon as x or a button arrives.
bool stop_within(uint16_t ms) {
  const uint32_t t0 = millis();
  while (millis() - t0 < ms) {
    wdt_reset();
    if (console::stop_requested(true)) return true;
    power::idle();
  }
  return false;
}

// --- t1: LEDs (each on alone for 0.5 s in order 1-4, then all on 0.5 s, all off 0.5 s; repeats)
void test_leds() {
  console::info(F("t1 LEDs: 1 ready (D37), 2 record (D36), 3 gps (D35), 4 event (D34) in turn, then all; x or a button ends"));
  ui::lines(F("t1 LEDs"), F("LED 1..4 em ordem"), F("depois todos"), F("botao: termina"));
  bool stop = false;
  for (uint8_t cycle = 0; !stop; ++cycle) {
    for (uint8_t k = 0; k < 6 && !stop; ++k) {
      const uint8_t mask = k < 4 ? uint8_t(1 << k) : k == 4 ? 0x0F : 0x00;
      leds::raw(mask);
      if (cycle == 0) {
        console::begin_line('I');
        out.print(F("t1 leds mask=0x"));
        console::print_hex(mask, 1);
        out.println();
      }
      stop = stop_within(500);
    }
  }
  leds::restore();
}

// --- t2: LCD (every character cell, the ROM arrows, then the 80 cells counted)
void test_lcd() {
  console::info(F("t2 LCD: patterns on the 20x4 screen, 1 s each; x or a button ends"));
  bool stop = false;
  for (uint8_t step = 0; !stop; step = uint8_t((step + 1) % 3)) {
    if (step == 0) {
      ui::lines(F("t2 Teste do LCD"), F("ABCDEFGHIJKLMNOPQRST"), F("abcdefghijklmnopqrst"), F("0123456789 !?+-*/=%"));
    } else if (step == 1) {
      ui::lines(F("Setas:"), F(""), F("Linha 3"), F("Linha 4"));
      for (uint8_t c = 0; c < lcd::kCols; ++c) lcd::put(1, c, c < lcd::kCols / 2 ? lcd::kArrowLeft : lcd::kArrowRight);
    } else {
      for (uint8_t r = 0; r < lcd::kRows; ++r)
        for (uint8_t c = 0; c < lcd::kCols; ++c) lcd::put(r, c, char('0' + (r * lcd::kCols + c) % 10));
    }
    lcd::flush();
    console::begin_line('I');
    out.print(F("t2 screen "));
    out.println(step + 1);
    stop = stop_within(1000);
  }
}

// --- t13: Bluetooth echo. Bytes from the module (UART2) are sent back to it and shown on UART0.
void test_bt_echo() {
  console::set_port(0);
  console::begin_line('I');
  out.print(F("t13 Bluetooth echo on UART2 at "));
  out.print(console::kBluetoothBaud);
  out.println(F(" Bd: bytes from the module come back to it and appear here; x or a button ends"));
  ui::lines(F("t13 Blue Tooth"), F("eco na UART2"), F("9600 Bd"), F("botao: termina"));
  uint32_t n = 0;
  // UART2 is read here, not by the console parser; only UART0 'x' or the keypad end the mode.
  while (true) {
    wdt_reset();
    bool stop = console::keypad_now() != console::kBtnNone;
    while (Serial.available() > 0)
      if (Serial.read() == 'x') stop = true;
    if (stop) break;
    while (Serial2.available() > 0) {
      const uint8_t c = uint8_t(Serial2.read());
      Serial2.write(c);
      out.write(c);
      ++n;
    }
    power::idle();
  }
  console::keypad_sync();
  console::begin_line('I');
  out.print(F("t13 end: bytes echoed="));
  out.println(n);
}

// --- t14: AT commands. UART0 <-> UART2 at the HC-05 AT-mode rate (KEY held high at power-on);
// ends on "xxx" from UART0 or a button, like t11.
void test_bt_at() {
  console::set_port(0);
  console::begin_line('I');
  out.print(F("t14 Bluetooth AT commands: UART0 <-> UART2 at "));
  out.print(console::kBluetoothAtBaud);
  out.println(F(" Bd (HC-05 AT mode: KEY high at power-on); end each command with CR LF; xxx or a button ends"));
  ui::lines(F("t14 BT - Cmds AT"), F("UART0 <-> UART2"), F("38400 Bd"), F("botao: termina"));
  console::flush();
  Serial2.end();
  console::bluetooth_begin(console::kBluetoothAtBaud);
  uint8_t xs = 0;
  while (true) {
    wdt_reset();
    while (Serial.available() > 0) {
      const int c = Serial.read();
      if (c == 'x') {
        ++xs;
        continue;
      }
      for (; xs; --xs) Serial2.write('x');  // an x that did not end the mode is passed on
      Serial2.write(uint8_t(c));
    }
    while (Serial2.available() > 0) out.write(uint8_t(Serial2.read()));
    if (xs >= 3 || console::keypad_now() != console::kBtnNone) break;
    power::idle();
  }
  Serial2.flush();
  Serial2.end();
  console::bluetooth_begin(console::kBluetoothBaud);
  console::keypad_sync();
  out.println();
  console::info(F("t14 end: UART2 back to 9600 Bd"));
}

// --- t3: keypad
void test_keypad() {
  console::info(F("t3 keypad: press buttons (or b<c|u|d|l|r>); x ends"));
  console::Event e;
  while (true) {
    wdt_reset();
    if (console::poll(&e)) {
      if (e.kind == console::Kind::stop) break;
      if (e.kind == console::Kind::button) {
        console::begin_line('I');
        out.print(F("button "));
        out.println(console::button_name(uint8_t(e.arg)));
      }
    }
    power::idle();
  }
}

// --- t4: I2C scan (bypass on so the AK8963 is visible)
void test_twi() {
  console::info(F("t4 TWI scan 0x08-0x77"));
  mpu::write_reg(reg::USER_CTRL, 0x00);
  mpu::write_reg(reg::INT_PIN_CFG, kIntPinCfg);
  uint8_t found = 0;
  for (uint8_t a = 0x08; a < 0x78; ++a) {
    wdt_reset();
    if (twi::probe(a) == twi::Status::ok) {
      console::begin_line('I');
      out.print(F("found 0x"));
      console::print_hex(a, 2);
      switch (a) {
        case 0x68: out.print(F(" MPU-9250")); break;
        case 0x0C: out.print(F(" AK8963")); break;
        case 0x50: case 0x54: out.print(F(" 24AA1025 #0")); break;
        case 0x51: case 0x55: out.print(F(" 24AA1025 #1")); break;
        default: break;
      }
      out.println();
      ++found;
    }
  }
  console::begin_line('I');
  out.print(F("t4 devices found: "));
  out.println(found);
}

// --- t5: accel + temperature + gyro at operation settings, 10 lines per second
void test_accel_gyro() {
  const mpu::ImuConfig cfg = {acq::settings.dlpf, kOpAccelFs, kOpGyroFs, kSampleRateDiv100Hz};
  if (!imu_up(cfg)) return;
  print_cfg(cfg);
  console::info(F("t5 ax ay az tp gx gy gz (raw); x ends"));
  mpu::data_ready_attach();
  uint16_t k = 0;
  while (!console::stop_requested(false)) {
    wdt_reset();
    if (!mpu::data_ready_wait(50)) {
      console::error(F("imu: data-ready timeout"));
      continue;
    }
    mpu::Raw r;
    uint8_t is;
    const twi::Status st = mpu::read_sample(&r, &is);
    if (++k % 10) continue;
    if (st != twi::Status::ok) {
      console::error(F("imu: read failed"));
      continue;
    }
    for (uint8_t i = 0; i < 7; ++i) {
      out.print(r.v[i]);
      out.print(i < 6 ? ' ' : '\n');
    }
  }
  mpu::data_ready_detach();
}

// --- t6: magnetometer
void test_mag() {
  if (!imu_up(kTable32)) return;
  const twi::Status s = mpu::mag_init();
  if (s != twi::Status::ok) {
    console::begin_line('E');
    out.print(F("magnetometer: AK8963 not available: "));
    out.println(twi::status_name(s));
    return;
  }
  print_cfg(kTable32);
  console::info(F("t6 hx hy hz st1 st2 (raw, 10 lines/s); x ends"));
  mpu::data_ready_attach();
  uint16_t k = 0;
  while (!console::stop_requested(false)) {
    wdt_reset();
    if (!mpu::data_ready_wait(50)) continue;
    uint8_t is;
    mpu::read_int_status(&is);
    int16_t h[3];
    uint8_t st1, st2;
    const twi::Status st = mpu::mag_read(h, &st1, &st2);
    if (++k % 10) continue;
    if (st != twi::Status::ok) {
      console::error(F("magnetometer: read failed"));
      continue;
    }
    out.print(h[0]); out.print(' '); out.print(h[1]); out.print(' '); out.print(h[2]);
    out.print(' '); out.print(st1); out.print(' '); out.print(st2);
    if (st2 & kMagSt2Hofl) out.print(F(" overflow"));
    out.println();
  }
  mpu::data_ready_detach();
}

// --- t7: SRAM pattern test over the whole 256 kB (destroys the stored acquisition)
uint8_t pattern(uint32_t a, uint8_t pass) { return uint8_t((a ^ (a >> 8) ^ (a >> 16)) + pass * 0x5B); }
void test_sram() {
  console::warn(F("t7 SRAM test overwrites the whole 256 kB (any stored acquisition is lost)"));
  const uint8_t ok = sram::begin();
  console::begin_line(ok == 3 ? 'I' : 'E');
  out.print(F("sram mode register: chip0 "));
  out.print(ok & 1 ? F("ok") : F("FAIL"));
  out.print(F(", chip1 "));
  out.println(ok & 2 ? F("ok") : F("FAIL"));
  uint32_t bad[2] = {0, 0};
  uint8_t buf[64];
  for (uint8_t pass = 0; pass < 2; ++pass) {
    for (uint32_t a = 0; a < 2 * kSramChipBytes; a += sizeof buf) {
      wdt_reset();
      for (uint8_t i = 0; i < sizeof buf; ++i) buf[i] = pattern(a + i, pass);
      sram::write(a, buf, sizeof buf);
    }
    for (uint32_t a = 0; a < 2 * kSramChipBytes; a += sizeof buf) {
      wdt_reset();
      sram::read(a, buf, sizeof buf);
      for (uint8_t i = 0; i < sizeof buf; ++i)
        if (buf[i] != pattern(a + i, pass)) ++bad[a >= kSramChipBytes ? 1 : 0];
    }
  }
  console::begin_line(bad[0] || bad[1] ? 'E' : 'I');
  out.print(F("t7 sram bad bytes: chip0="));
  out.print(bad[0]);
  out.print(F(" chip1="));
  out.println(bad[1]);
}

// --- t8: 24AA1025 test, non-destructive: last page of each block saved, patterned, restored
void test_eeprom() {
  const uint8_t present = eeprom_ext::probe_all();
  uint8_t save[kEepromPage], pat[kEepromPage];
  for (uint8_t blk = 0; blk < 4; ++blk) {
    wdt_reset();
    const uint32_t base = (uint32_t(blk & 1) << 17) | (uint32_t(blk >> 1) << 16);
    const uint32_t a = base + 0x10000UL - kEepromPage;
    console::begin_line('I');
    out.print(F("t8 eeprom 0x"));
    console::print_hex(eeprom_ext::i2c_address(a), 2);
    if (!(present & (1 << blk))) {  // probe_all bit = blk (chip = blk & 1, block = blk >> 1)
      out.println(F(": no answer"));
      continue;
    }
    twi::Status s = eeprom_ext::read(a, save, kEepromPage);
    for (uint8_t i = 0; i < kEepromPage; ++i) pat[i] = uint8_t(i * 7 + blk);
    if (s == twi::Status::ok) s = eeprom_ext::write_page(a, pat, kEepromPage);
    const twi::Status r = eeprom_ext::write_page(a, save, kEepromPage);
    out.print(F(": pattern "));
    out.print(twi::status_name(s));
    out.print(F(", restore "));
    out.println(twi::status_name(r));
  }
}

// --- t9 / t10 / t11: GPS
void test_gps(uint8_t n) {
  if (n == 9) console::info(F("t9 GPS raw NMEA echo; x ends"));
  if (n == 10) console::info(F("t10 GPS interpreted fields once per second; x ends"));
  if (n == 11) console::info(F("t11 GPS bridge UART0 <-> UART3 (u-center); send xxx or press a button to end"));
  uint32_t t_last = millis();
  uint8_t xs = 0;
  while (true) {
    wdt_reset();
    if (n == 11) {
      while (Serial.available() > 0) {
        const int c = Serial.read();
        Serial3.write(uint8_t(c));
        xs = (c == 'x') ? uint8_t(xs + 1) : 0;
      }
      if (xs >= 3 || console::keypad_now() != console::kBtnNone) break;
    } else if (console::stop_requested(false)) {
      break;
    }
    gps::poll_idle(n != 10);
    if (n == 10 && millis() - t_last >= 1000) {
      t_last = millis();
      gps::print_current();
    }
    power::idle();
  }
}

// --- t12: MPU -> MATLAB stream (thesis Appendix A "Calibração do giroscópio": waits for "[m",
// then 55555, then "address index ax ay az gx gy gz hx hy hz" lines)
void test_matlab_stream() {
  if (!imu_up(kTable32)) return;
  mpu::mag_init();
  print_cfg(kTable32);
  console::info(F("t12 MATLAB stream [m"));
  out.println(F("55555"));
  mpu::data_ready_attach();
  uint32_t idx = 0;
  int16_t h[3] = {0, 0, 0};
  while (!console::stop_requested(false)) {
    wdt_reset();
    if (!mpu::data_ready_wait(50)) continue;
    mpu::Raw r;
    uint8_t is, st1 = 0, st2 = 0;
    if (mpu::read_sample(&r, &is) != twi::Status::ok) continue;
    if (mpu::mag_state.present) {
      int16_t v[3];
      if (mpu::mag_read(v, &st1, &st2) == twi::Status::ok && (st1 & kMagSt1Drdy) && !(st2 & kMagSt2Hofl)) {
        h[0] = v[0]; h[1] = v[1]; h[2] = v[2];
      }
    }
    out.print((idx % kMpuRecords) * kMpuRecordBytes);
    out.print(' ');
    out.print(idx);
    const int16_t vals[9] = {r.v[0], r.v[1], r.v[2], r.v[4], r.v[5], r.v[6], h[0], h[1], h[2]};
    for (uint8_t i = 0; i < 9; ++i) {
      out.print(' ');
      out.print(vals[i]);
    }
    out.println();
    ++idx;
  }
  mpu::data_ready_detach();
  console::info(F("t12 end"));
}

// --- o6/o7: magnetometer capture for MATLAB (Appendix A: "#[", ASA x y z, then hx hy hz
// triplets, end 22222)
void op_mag_capture(int32_t n) {
  if (!imu_up(kTable32)) return;
  const twi::Status s = mpu::mag_init();
  if (s != twi::Status::ok) {
    console::begin_line('E');
    out.print(F("magnetometer: AK8963 not available: "));
    out.println(twi::status_name(s));
    return;
  }
  console::begin_line('I');
  out.print('o');
  out.print(n);
  out.println(F(" magnetometer capture for MATLAB: rotate slowly; x ends"));
  out.println(F("#["));
  out.print(mpu::mag_state.asa[0]); out.print(' ');
  out.print(mpu::mag_state.asa[1]); out.print(' ');
  out.println(mpu::mag_state.asa[2]);
  mpu::data_ready_attach();
  while (!console::stop_requested(false)) {
    wdt_reset();
    if (!mpu::data_ready_wait(50)) continue;
    uint8_t is, st1, st2;
    mpu::read_int_status(&is);
    int16_t h[3];
    if (mpu::mag_read(h, &st1, &st2) != twi::Status::ok) continue;
    if (!(st1 & kMagSt1Drdy) || (st2 & kMagSt2Hofl)) continue;  // only fresh, valid readings
    out.print(h[0]); out.print(' '); out.print(h[1]); out.print(' '); out.println(h[2]);
  }
  mpu::data_ready_detach();
  out.println(F("22222 22222 22222"));
}

// --- o8: accelerometer capture for MATLAB least squares (thesis 2.14, thesis 2.15, thesis 2.16,
// thesis 2.17): per static pose, a
// button press, 160 discarded samples, then 100 lines "pose ax ay az"; x ends.
void op_accel_capture() {
  if (!imu_up(kTable32)) return;
  print_cfg(kTable32);
  console::info(F("o8 accelerometer capture for MATLAB: per pose press a button; x ends"));
  out.println(F("#["));
  mpu::data_ready_attach();
  for (uint16_t pose = 1;; ++pose) {
    console::begin_line('P');
    out.print(F("pose "));
    out.print(pose);
    out.println(F(": hold the box still in a new orientation, then press a button (bc); x ends"));
    if (!console::wait_confirm()) break;
    mpu::data_ready_clear();
    for (uint16_t i = 0; i < uint16_t(kSixPointDiscard) + 100; ++i) {
      wdt_reset();
      mpu::Raw r;
      uint8_t is;
      if (!mpu::data_ready_wait(50) || mpu::read_sample(&r, &is) != twi::Status::ok) continue;
      if (i < kSixPointDiscard) continue;
      out.print(pose); out.print(' ');
      out.print(r.v[0]); out.print(' '); out.print(r.v[1]); out.print(' '); out.println(r.v[2]);
    }
  }
  mpu::data_ready_detach();
  out.println(F("22222 22222 22222 22222"));
}

void test_imu_self_test() {
  uint8_t who;
  twi::Status st;
  if (!mpu::who_am_i(&who, &st)) {
    console::error(F("imu: no MPU-9250 at 0x68"));
    return;
  }
  mpu::data_ready_attach();
  console::info(F("t15 IMU self-test (AN-MPU-9250A-03): keep the box still"));
  mpu::ImuSelfTest r;
  mpu::imu_self_test(&r);
  mpu::data_ready_detach();
  if (r.bus != twi::Status::ok) {
    console::begin_line('E');
    out.print(F("imu self-test: bus failure: "));
    out.println(twi::status_name(r.bus));
    return;
  }
  static const char* const kAxis[6] = {"ax", "ay", "az", "gx", "gy", "gz"};
  for (uint8_t i = 0; i < 6; ++i) {
    console::begin_line('I');
    out.print(kAxis[i]);
    out.print(F(" off="));
    out.print(r.off[i]);
    out.print(F(" on="));
    out.print(r.on[i]);
    out.print(F(" code="));
    out.print(r.code[i]);
    out.print(F(" ratio%="));
    out.println(r.ratio_pct[i]);
  }
  console::begin_line(r.pass ? 'I' : 'W');
  out.println(r.pass ? F("IMU self-test passed") : F("IMU self-test FAILED"));
}

void test_mag_self_test() {
  if (!imu_up(kTable32)) return;
  console::info(F("t16 magnetometer self-test (AK8963 datasheet 9.4.4)"));
  mpu::MagSelfTest r;
  mpu::mag_self_test(&r);
  if (r.bus != twi::Status::ok || !r.data_ready) {
    console::begin_line('E');
    out.print(F("mag self-test: "));
    out.println(r.bus != twi::Status::ok ? twi::status_name(r.bus) : "no DRDY within 100 ms");
    return;
  }
  console::begin_line('I');
  out.print(F("hx="));
  out.print(r.adj[0]);
  out.print(F(" hy="));
  out.print(r.adj[1]);
  out.print(F(" hz="));
  out.print(r.adj[2]);
  out.print(F(" (raw "));
  out.print(r.raw[0]); out.print(' '); out.print(r.raw[1]); out.print(' '); out.print(r.raw[2]);
  out.print(F(") ASAx="));
  out.print(mpu::mag_state.asa[0]);
  out.print(F(" ASAy="));
  out.print(mpu::mag_state.asa[1]);
  out.print(F(" ASAz="));
  out.println(mpu::mag_state.asa[2]);
  console::begin_line(r.pass ? 'I' : 'W');
  out.println(r.pass ? F("MAG self-test passed") : F("MAG self-test FAILED"));
}

void test_status() {
  console::begin_line('I');
  out.print(F("t17 status: stack_free_min="));
  out.print(stack_free_bytes());
  out.print(F(" i2c_failed="));
  out.print(twi::stats.transfers_failed);
  out.print(F(" i2c_timeouts="));
  out.print(twi::stats.timeouts);
  out.print(F(" drdy_edges="));
  out.print(mpu::data_ready_edges());
  out.print(F(" gps_ok="));
  out.print(gps::stats.sentences_ok);
  out.print(F(" gps_bad="));
  out.println(gps::stats.sentences_bad);
  acq::print_settings();
}

}  // namespace

uint16_t stack_free_bytes() {
  const uint8_t* p = &_end;
  uint16_t n = 0;
  while (p + n < reinterpret_cast<const uint8_t*>(RAMEND) && p[n] == 0xC5) ++n;
  return n;
}

void run_test(int32_t n) {
  switch (n) {
    case 3: test_keypad(); break;
    case 4: test_twi(); break;
    case 5: test_accel_gyro(); break;
    case 6: test_mag(); break;
    case 7: test_sram(); break;
    case 8: test_eeprom(); break;
    case 9: case 10: case 11: test_gps(uint8_t(n)); break;
    case 12: test_matlab_stream(); break;
    case 15: test_imu_self_test(); break;
    case 16: test_mag_self_test(); break;
    case 17: test_status(); break;
    case 1: test_leds(); break;
    case 2: test_lcd(); break;
    case 13: test_bt_echo(); break;
    case 14: test_bt_at(); break;
    default: console::error(F("no such test mode (t1-t17)")); break;
  }
}

void run_operation(int32_t n) {
  switch (n) {
    case 1: acq::run(); break;
    case 2:
      console::info(F("o2 dump of the 24AA1025 copy"));
      if (!acq::load_from_eeprom()) {
        console::error(F("o2: no valid copy in the 24AA1025 pair (configuration area unreadable or empty)"));
        break;
      }
      dump::full(acq::op, dump::Source::ext_eeprom);
      break;
    case 3:
      console::info(F("o3 dump of the SRAM (last acquisition of this power cycle)"));
      if (acq::op.ext_version != kOpExtVersion) {
        console::error(F("o3: no acquisition since power-on"));
        break;
      }
      dump::full(acq::op, dump::Source::sram);
      break;
    case 5: factory::run(); break;
    case 6: case 7: op_mag_capture(n); break;
    case 8: op_accel_capture(); break;
    default: console::error(F("no such operation mode (o1, o2, o3, o5, o6, o7, o8)")); break;
  }
}

}  // namespace modes
