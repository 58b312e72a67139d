#include "factory.h"

#include <Arduino.h>
#include <avr/eeprom.h>
#include <avr/wdt.h>
#include <string.h>

#include "console.h"
#include "defs.h"
#include "dump.h"
#include "gps.h"
#include "mpu9250.h"
#include "power.h"
#include "records.h"
#include "ui.h"

namespace factory {

namespace {

using console::out;

FactoryRecord g_rec;

const mpu::ImuConfig kTable32 = {kCalDlpf, kCalAccelFs, kCalGyroFs, kSampleRateDiv100Hz};

bool abort_requested() { return console::stop_requested(false); }

// Writes the record and reads every byte back; retries a mismatching byte up to 3 times.
bool write_verified(const FactoryRecord& r) {
  const uint8_t* src = reinterpret_cast<const uint8_t*>(&r);
  // CF_OK (bytes 0-1) last: an interrupted write never leaves a record marked complete.
  for (uint16_t j = 0; j < sizeof r; ++j) {
    const uint16_t i = (j + 2) % sizeof r;
    uint8_t* dst = reinterpret_cast<uint8_t*>(i);
    bool ok = false;
    for (uint8_t k = 0; k < 3 && !ok; ++k) {
      eeprom_update_byte(dst, src[i]);
      ok = eeprom_read_byte(dst) == src[i];
    }
    wdt_reset();
    if (!ok) {
      console::begin_line('E');
      out.print(F("internal EEPROM: verify failed at byte "));
      out.println(i);
      return false;
    }
  }
  return true;
}

// n samples of ax ay az tp gx gy gz at data-ready: sums, means, first and last (item 3).
bool capture_stats(uint16_t n) {
  mpu::Raw raw;
  uint8_t is;
  int32_t sum[7] = {0, 0, 0, 0, 0, 0, 0};
  mpu::data_ready_clear();
  for (uint16_t i = 0; i < n; ++i) {
    wdt_reset();
    if (!mpu::data_ready_wait(50) || mpu::read_sample(&raw, &is) != twi::Status::ok) {
      console::error(F("imu: sample lost during the statistics capture"));
      return false;
    }
    for (uint8_t k = 0; k < 7; ++k) {
      sum[k] += raw.v[k];
      if (i == 0) g_rec.first[k] = raw.v[k];
      g_rec.last[k] = raw.v[k];
    }
  }
  for (uint8_t k = 0; k < 7; ++k) {
    g_rec.sum[k] = sum[k];
    g_rec.mean[k] = int16_t(sum[k] / int32_t(n));
  }
  return true;
}

// One six-point pose: wait for a button, discard 160 samples, mean of 30 (thesis 3.4.2 item 6).
bool capture_pose(uint8_t axis, int16_t* out_mean) {
  mpu::Raw raw;
  uint8_t is;
  mpu::data_ready_clear();
  int32_t s = 0;
  for (uint16_t i = 0; i < uint16_t(kSixPointDiscard) + kSixPointMean; ++i) {
    wdt_reset();
    if (!mpu::data_ready_wait(50) || mpu::read_sample(&raw, &is) != twi::Status::ok) return false;
    if (i >= kSixPointDiscard) s += raw.v[axis];
  }
  *out_mean = int16_t(s / kSixPointMean);
  return true;
}

bool six_point() {
  static const char* const kPose[6] = {"X axis up", "X axis down", "Y axis up", "Y axis down", "Z axis up", "Z axis down"};
  for (uint8_t p = 0; p < 6; ++p) {
    console::begin_line('P');
    out.print(F("six-point "));
    out.print(p + 1);
    out.print(F("/6: place the box with the "));
    out.print(kPose[p]);
    out.println(F(", then press a button (bc) or x to abort"));
    ui::six_point(uint8_t(p + 1), p);
    if (!console::wait_confirm()) return false;
    ui::line(2, F("Medindo..."));
    if (!capture_pose(uint8_t(p / 2), &g_rec.six_point[p])) {
      console::error(F("imu: sample lost during a six-point pose"));
      return false;
    }
    console::begin_line('I');
    out.print(F("six-point "));
    out.print(p + 1);
    out.print(F(" mean="));
    out.println(g_rec.six_point[p]);
  }
  return true;
}

// Magnetometer min/max while the user rotates the box (B.5), started by a button (B.5 counts
// 5 s down instead) and ended by a button or x. False if x came at the start prompt.
bool mag_min_max() {
  int16_t* mm = g_rec.h_minmax;
  for (uint8_t k = 0; k < 3; ++k) {
    mm[2 * k] = 32767;
    mm[2 * k + 1] = -32768;
  }
  console::prompt(F("magnetometer: press a button (bc) to start, then rotate the box slowly in all directions"));
  ui::lines(F("o5 Magnetometro"), F("Botao: inicia"), F("e gire a caixa em"), F("todas as direcoes"));
  if (!console::wait_confirm()) return false;
  console::prompt(F("magnetometer: collecting min/max; press a button (bc) or x to finish"));
  ui::lines(F("o5 Magnetometro"), F("Girando: min/max"), F("Botao: termina"));
  uint32_t n = 0;
  uint8_t is;
  mpu::data_ready_clear();
  while (true) {
    wdt_reset();
    if (console::stop_requested(true)) break;
    if (!mpu::data_ready_wait(50)) continue;
    mpu::read_int_status(&is);
    int16_t h[3];
    uint8_t st1, st2;
    if (mpu::mag_read(h, &st1, &st2) != twi::Status::ok) continue;
    if (!(st1 & kMagSt1Drdy) || (st2 & kMagSt2Hofl)) continue;
    for (uint8_t k = 0; k < 3; ++k) {
      if (h[k] < mm[2 * k]) mm[2 * k] = h[k];
      if (h[k] > mm[2 * k + 1]) mm[2 * k + 1] = h[k];
    }
    ++n;
  }
  bool ok = n >= 10;
  int32_t half[3];
  for (uint8_t k = 0; k < 3; ++k) {
    half[k] = (int32_t(mm[2 * k + 1]) - mm[2 * k]) / 2;
    if (half[k] <= 0) ok = false;
  }
  if (ok) {
    const int32_t avg = (half[0] + half[1] + half[2]) / 3;  // thesis 2.25
    for (uint8_t k = 0; k < 3; ++k) {
      g_rec.h_off_x10[k] = int16_t((int32_t(mm[2 * k + 1]) + mm[2 * k]) * 10 / 2);  // thesis 2.22
      g_rec.h_scale_x10[k] = int16_t((avg * 10 + half[k] / 2) / half[k]);          // thesis 2.24
    }
  }
  g_rec.mag_ok = ok ? kCodeYes : kCodeNo;
  console::begin_line(ok ? 'I' : 'W');
  out.print(F("magnetometer min/max from "));
  out.print(n);
  out.print(F(" samples: hx "));
  out.print(mm[0]);
  out.print(' ');
  out.print(mm[1]);
  out.print(F(" hy "));
  out.print(mm[2]);
  out.print(' ');
  out.print(mm[3]);
  out.print(F(" hz "));
  out.print(mm[4]);
  out.print(' ');
  out.println(mm[5]);
  return true;
}

void copy_text(char* dst, uint8_t size, const char* src) {
  memset(dst, 0, size);
  strncpy(dst, src, size - 1);
}

}  // namespace

void run() {
  console::info(F("o5 factory calibration (x aborts; nothing is stored unless every step runs)"));
  ui::lines(F("o5 Calib. fabrica"), F("Mantenha parada"));
  memset(&g_rec, 0, sizeof g_rec);
  g_rec.ok = kCodeNo;
  // Item 1: header. Date from the GPS when an RMC with a date arrived, else CF_HOJE.
  gps::poll_idle();
  const char* d = gps::date_ddmmyy();
  char date[9];
  if (strlen(d) == 6) {
    date[0] = d[0]; date[1] = d[1]; date[2] = '/'; date[3] = d[2]; date[4] = d[3]; date[5] = '/';
    date[6] = d[4]; date[7] = d[5]; date[8] = '\0';
    copy_text(g_rec.date, sizeof g_rec.date, date);
  } else {
    copy_text(g_rec.date, sizeof g_rec.date, CF_DEFAULT_DATE);
  }
  copy_text(g_rec.place, sizeof g_rec.place, CF_DEFAULT_PLACE);
  copy_text(g_rec.g_standard, sizeof g_rec.g_standard, CF_G_STANDARD);
  copy_text(g_rec.g_local, sizeof g_rec.g_local, CF_G_LOCAL);
  g_rec.g_standard_milli = kGStandardMilli;
  g_rec.g_local_milli = kGLocalMilli;
  g_rec.rate_hz = kCfRateHz;
  g_rec.dlpf = kCalDlpf;
  g_rec.count = kCfSamples;
  g_rec.accel_fs = kCalAccelFs;
  g_rec.gyro_fs = kCalGyroFs;

  uint8_t who = 0;
  twi::Status st;
  if (!mpu::who_am_i(&who, &st)) {
    console::begin_line('E');
    out.print(F("imu: no MPU-9250 at 0x68 ("));
    out.print(st == twi::Status::ok ? "unexpected WHO_AM_I" : twi::status_name(st));
    out.println(F("): factory calibration aborted, EEPROM unchanged"));
    return;
  }
  g_rec.who_am_i = who;
  mpu::data_ready_attach();
  bool done = false;
  do {
    // Item 2: Table 3.2 configuration, wait CF_ESPERA seconds before measuring.
    if ((st = mpu::configure(kTable32)) != twi::Status::ok) {
      console::error(F("imu: configuration failed"));
      break;
    }
    console::begin_line('I');
    out.print(F("keep the box still: statistics start in "));
    out.print(kCfWaitS);
    out.println(F(" s"));
    bool aborted = false;
    for (uint8_t s = 0; s < kCfWaitS && !aborted; ++s) {
      ui::countdown(uint8_t(kCfWaitS - s));
      power::delay_ms(1000);
      aborted = abort_requested();
    }
    if (aborted) break;
    // Item 3: means, sums, first and last of CF_QTD_MED samples.
    ui::line(2, F("Estatisticas..."));
    if (!capture_stats(kCfSamples)) break;
    console::info(F("statistics stored (means, sums, first, last)"));
    // Item 4-5: self-tests.
    ui::line(2, F("Self-test IMU..."));
    mpu::ImuSelfTest ist;
    mpu::imu_self_test(&ist);
    g_rec.st_ok = ist.pass ? kCodeYes : kCodeNo;
    for (uint8_t k = 0; k < 6; ++k) {
      g_rec.st_off[k] = ist.off[k];
      g_rec.st_on[k] = ist.on[k];
      g_rec.st_reg[k] = ist.code[k];
      g_rec.st_tol[k] = ist.ratio_pct[k];
    }
    console::begin_line(ist.pass ? 'I' : 'W');
    out.print(F("imu self-test: "));
    out.println(ist.bus != twi::Status::ok ? twi::status_name(ist.bus) : (ist.pass ? "passed" : "FAILED"));
    if ((st = mpu::configure(kTable32)) != twi::Status::ok) break;
    const twi::Status ms = mpu::mag_init();
    if (ms != twi::Status::ok) {
      console::begin_line('E');
      out.print(F("magnetometer: AK8963 not available ("));
      out.print(twi::status_name(ms));
      out.println(F(")"));
    }
    for (uint8_t k = 0; k < 3; ++k) g_rec.asa[k] = mpu::mag_state.asa[k];
    ui::line(2, F("Self-test mag..."));
    mpu::MagSelfTest mst;
    mpu::mag_self_test(&mst);
    g_rec.sth_ok = mst.pass ? kCodeYes : kCodeNo;
    for (uint8_t k = 0; k < 3; ++k) g_rec.sth[k] = mst.adj[k];
    console::begin_line(mst.pass ? 'I' : 'W');
    out.print(F("magnetometer self-test: "));
    out.print(mst.pass ? F("passed") : F("FAILED"));
    out.print(F(" hx="));
    out.print(mst.adj[0]);
    out.print(F(" hy="));
    out.print(mst.adj[1]);
    out.print(F(" hz="));
    out.println(mst.adj[2]);
    // Item 6: six-point accelerometer capture at Table 3.2 settings (+-2 g).
    if (!six_point()) break;
    // Item 7: magnetometer min/max.
    if (mpu::mag_state.present) {
      if (!mag_min_max()) break;
    } else {
      g_rec.mag_ok = kCodeNo;
    }
    done = true;
  } while (false);
  mpu::data_ready_detach();
  if (!done) {
    console::warn(F("o5 factory calibration aborted: EEPROM unchanged"));
    ui::lines(F("o5 Calib. fabrica"), F("cancelada"), F("EEPROM inalterada"));
    return;
  }
  g_rec.ok = kCodeYes;
  eeprom_update_word(reinterpret_cast<uint16_t*>(0), kCodeNo);  // invalid while being rewritten
  if (!write_verified(g_rec)) {
    console::error(F("o5: factory record NOT stored correctly"));
    ui::lines(F("o5 Calib. fabrica"), F("ERRO ao gravar"), F("na EEPROM interna"));
    return;
  }
  console::info(F("factory record stored in the internal EEPROM and verified"));
  ui::lines(F("o5 Calib. gravada"), F("EEPROM verificada"));
  dump::version_line();
  dump::factory_section();
  dump::end_marker();
}

}  // namespace factory
