#include "acquisition.h"

#include <Arduino.h>
#include <avr/eeprom.h>
#include <avr/wdt.h>
#include <math.h>
#include <string.h>

#include "console.h"
#include "defs.h"
#include "dump.h"
#include "events.h"
#include "ext_eeprom.h"
#include "gps.h"
#include "lcd.h"
#include "leds.h"
#include "mpu9250.h"
#include "power.h"
#include "rollover.h"
#include "spi_sram.h"
#include "ui.h"

namespace acq {

Settings settings;
OpRecord op;

namespace {

using console::out;

constexpr int16_t kInvalid = -32768;  // "no valid value" in a record (see README, "Records")
// Magnetometer reading not new (ST1.DRDY = 0): hx = hy = hz = -32767, a value the AK8963 never
// outputs in 16-bit mode (+-32760); the reading it would repeat is the previous record's.
constexpr int16_t kMagNotNew = -32767;
constexpr uint8_t kImuAttempts = 5;
constexpr int16_t kClipCounts = 32112;  // 98 % of full scale
// LCD bytes per 10 ms sample while recording, in at most 4 samples of 10 (none with GPS or
// rollover work): about 8 us of CPU per byte (Timer2 interrupt), at most 0.4 % of a period; a
// full 84-byte redraw takes about 0.5 s.
constexpr uint8_t kLcdBytesPerSample = 4;

// Samples recorded as 7 right-aligned ASCII digits, counted up per sample (no division while
// sampling; the live status copies it to the LCD).
void count_up(char* d) {
  for (int8_t i = 6; i >= 0; --i) {
    if (d[i] == ' ') {
      d[i] = '1';
      return;
    }
    if (d[i] != '9') {
      ++d[i];
      return;
    }
    d[i] = '0';
  }
}
inline int16_t abs16(int16_t v) { return v == -32768 ? 32767 : (v < 0 ? int16_t(-v) : v); }

void init_record() {
  memset(&op, 0, sizeof op);
  op.ok = op.crashed = op.st_ok = op.sth_ok = op.cf_ok = op.cfh_ok = kCodeNo;
  for (uint8_t i = 0; i < 6; ++i) op.trig_axis[i] = kCodeNo;
  op.user_break = kCodeNo;
  op.op_rate_div = kSampleRateDiv100Hz;
  op.op_dlpf = settings.dlpf;
  op.op_accel_fs = kOpAccelFs;
  op.op_gyro_fs = kOpGyroFs;
  op.op_mag_cntl1 = kMagModeCont2_16bit;
  op.pc_rate_div = kSampleRateDiv100Hz;
  op.pc_dlpf = settings.dlpf;
  op.pc_accel_fs = kOpAccelFs;
  op.pc_gyro_fs = kOpGyroFs;
  op.pc_mag_cntl1 = kMagModeCont2_16bit;
  for (uint8_t i = 0; i < 3; ++i) {
    op.lim[i] = settings.lim_accel_g;
    op.lim[3 + i] = settings.lim_gyro_dps;
  }
  op.trig_gps_addr = 0xFFFFFFFFUL;
  op.ext_version = kOpExtVersion;
  op.serial = events::device.serial;
  op.event_counter = events::device.event_counter;
  op.event_slot = 0xFF;
  op.rollover_on = settings.rollover ? 1 : 0;
  op.post_trigger = settings.post_trigger;
  op.gps_next_addr = kGpsAreaStart;
  op.reset_cause = GPIOR0;  // MCUSR saved at boot (blackbox.ino)
  // Flags carried over from the factory record (thesis 3.2.1: "passed self-test", "CF exists").
  FactoryRecord f;
  eeprom_read_block(&f, reinterpret_cast<const void*>(0), sizeof f);
  // Self-tests run only in o5, whose record is written only when every step ran: no record =
  // not run (0), otherwise CF_ST_OK / CF_STH_OK say passed (1) or failed (2).
  op.imu_st = op.mag_st = 0;
  if (f.ok == kCodeYes) {
    op.imu_st = f.st_ok == kCodeYes ? 1 : 2;
    op.mag_st = f.sth_ok == kCodeYes ? 1 : 2;
    op.cf_ok = kCodeYes;
    op.st_ok = f.st_ok == kCodeYes ? kCodeYes : kCodeNo;
    op.sth_ok = f.sth_ok == kCodeYes ? kCodeYes : kCodeNo;
    op.cfh_ok = f.mag_ok == kCodeYes ? kCodeYes : kCodeNo;
  }
}

bool bring_up_imu() {
  const mpu::ImuConfig cfg = {settings.dlpf, kOpAccelFs, kOpGyroFs, kSampleRateDiv100Hz};
  for (uint8_t attempt = 1; attempt <= kImuAttempts; ++attempt) {
    wdt_reset();
    uint8_t who = 0;
    twi::Status st;
    if (mpu::who_am_i(&who, &st)) {
      op.who_am_i = who;
      st = mpu::configure(cfg);
      if (st == twi::Status::ok) return true;
      console::begin_line('E');
      out.print(F("imu: configuration failed: "));
      out.println(twi::status_name(st));
    } else {
      console::begin_line('E');
      out.print(F("imu: no MPU-9250 at 0x68 ("));
      if (st == twi::Status::ok) {
        out.print(F("WHO_AM_I=0x"));
        console::print_hex(who, 2);
      } else {
        out.print(twi::status_name(st));
      }
      out.print(F("), attempt "));
      out.print(attempt);
      out.print('/');
      out.println(kImuAttempts);
    }
    if (console::stop_requested(false)) return false;
    power::delay_ms(1000);
  }
  return false;
}

// Mag sample policy for a record: fresh value; previous value when not ready; kInvalid on
// overflow, absence or a bus error.
int16_t g_last_h[3] = {kInvalid, kInvalid, kInvalid};
void mag_for_record(int16_t h[3]) {
  if (!mpu::mag_state.present) {
    h[0] = h[1] = h[2] = kInvalid;
    return;
  }
  uint8_t st1 = 0, st2 = 0;
  int16_t v[3];
  if (mpu::mag_read(v, &st1, &st2) != twi::Status::ok) {
    h[0] = h[1] = h[2] = kInvalid;
    return;
  }
  if (st1 & kMagSt1Drdy) {
    if (st2 & kMagSt2Hofl) {
      ++op.mag_overflow;
      g_last_h[0] = g_last_h[1] = g_last_h[2] = kInvalid;
    } else {
      g_last_h[0] = v[0];
      g_last_h[1] = v[1];
      g_last_h[2] = v[2];
    }
    h[0] = g_last_h[0];
    h[1] = g_last_h[1];
    h[2] = g_last_h[2];
  } else {
    ++op.mag_not_ready;
    h[0] = h[1] = h[2] = kMagNotNew;
  }
}

void poweron_calibration() {
  // Discard 10 samples so the DLPF output has settled after configuration.
  mpu::Raw raw;
  uint8_t is;
  int32_t sum[7] = {0, 0, 0, 0, 0, 0, 0};
  uint8_t got = 0;
  mpu::data_ready_clear();
  for (uint8_t i = 0; i < 10 + kOpPoweronSamplesAg; ++i) {
    wdt_reset();
    if (!mpu::data_ready_wait(50) || mpu::read_sample(&raw, &is) != twi::Status::ok) continue;
    if (i < 10) continue;
    for (uint8_t k = 0; k < 7; ++k) sum[k] += raw.v[k];
    ++got;
  }
  op.pc_count_ag = got;
  for (uint8_t k = 0; k < 7; ++k) op.pc_mean[k] = got ? int16_t(sum[k] / got) : 0;
  int32_t hs[3] = {0, 0, 0};
  uint8_t hn = 0;
  if (mpu::mag_state.present) {
    const uint32_t t0 = millis();
    while (hn < kOpPoweronSamplesMag && millis() - t0 < 2000) {
      wdt_reset();
      if (!mpu::data_ready_wait(50)) continue;
      mpu::read_int_status(&is);  // keep the data-ready latch moving
      uint8_t st1, st2;
      int16_t v[3];
      if (mpu::mag_read(v, &st1, &st2) != twi::Status::ok) continue;
      if (!(st1 & kMagSt1Drdy) || (st2 & kMagSt2Hofl)) continue;
      for (uint8_t k = 0; k < 3; ++k) hs[k] += v[k];
      ++hn;
    }
  }
  op.pc_count_mag = hn;
  for (uint8_t k = 0; k < 3; ++k) op.pc_h[k] = hn ? int16_t(hs[k] / hn) : 0;
  op.ok = (got == kOpPoweronSamplesAg) ? kCodeYes : kCodeNo;
  console::begin_line('I');
  out.print(F("power-on calibration: ag samples="));
  out.print(got);
  out.print(F(" mag samples="));
  out.print(hn);
  out.print(F(" mean ax ay az tp gx gy gz ="));
  for (uint8_t k = 0; k < 7; ++k) {
    out.print(' ');
    out.print(op.pc_mean[k]);
  }
  out.println();
}

// Delta-V over a sliding 150 ms window (Part 563.5 / UN R160 measure it over 150 ms for the
// trigger and lock thresholds): |sum of (a - a_power_on) * dt| over the last 15 samples, all
// three axes (the box does not know its mounting). Clipped samples make it a lower bound.
class DeltaV {
 public:
  void begin(const int16_t a0[3]) {
    memset(this, 0, sizeof *this);
    for (uint8_t k = 0; k < 3; ++k) a0_[k] = a0[k];
  }
  void add(const int16_t a[3]) {
    for (uint8_t k = 0; k < 3; ++k) {
      const int16_t d = int16_t(constrain(int32_t(a[k]) - a0_[k], -32767L, 32767L));
      sum_[k] += int32_t(d) - int32_t(win_[i_][k]);  // AVR int is 16 bits
      win_[i_][k] = d;
    }
    i_ = uint8_t((i_ + 1) % kN);
  }
  // Squared window sum (counts^2): cheap enough per sample; the root is taken once.
  float magnitude2() const {
    const float x = float(sum_[0]), y = float(sum_[1]), z = float(sum_[2]);
    return x * x + y * y + z * z;
  }
  static uint16_t to_kmh_x10(float m2) {
    // counts * (9.80665 / 2048) m/s^2 * 0.01 s * 3.6 km/h per m/s * 10
    const float v = sqrtf(m2) * (9.80665f / 2048.0f * 0.01f * 3.6f * 10.0f);
    return v > 65535.0f ? 65535 : uint16_t(v + 0.5f);
  }

 private:
  static constexpr uint8_t kN = 15;  // 150 ms at 100 Hz
  int16_t win_[kN][3];
  int32_t sum_[3];
  int16_t a0_[3];
  uint8_t i_;
};

// Event table and lock (events.h) for a triggered acquisition.
void record_event() {
  events::EventEntry e;
  memset(&e, 0, sizeof e);
  e.source = op.trig_source;
  e.lock_reason = op.trig_source == events::kSrcRollover ? events::kLockRollover
                  : op.delta_v_x10 >= events::kLockDeltaVx10 ? events::kLockDeltaV
                                                             : events::kNotLocked;
  e.delta_v_x10 = op.delta_v_x10;
  e.tilt_deg = op.peak_tilt_deg;
  e.clipped = op.clipped;
  e.samples = op.samples_written;
  e.trigger_index = op.trig_index;
  memcpy(e.date, op.crash_date, sizeof e.date - 1);
  memcpy(e.time, op.crash_time, sizeof e.time - 1);
  op.lock_reason = e.lock_reason;
  op.event_number = events::record(&e, &op.event_slot);
  op.event_counter = events::device.event_counter;
  console::begin_line(op.event_slot == 0xFF ? 'W' : 'I');
  out.print(F("event "));
  out.print(op.event_number);
  out.print(F(": source="));
  out.print(op.trig_source == events::kSrcRollover ? F("rollover") : F("threshold"));
  out.print(F(" delta_v_kmh_x10="));
  out.print(op.delta_v_x10);
  out.print(F(" locked="));
  out.print(op.lock_reason != events::kNotLocked ? F("yes") : F("no"));
  if (op.event_slot == 0xFF) out.print(F(" NOT STORED: event table full of locked events"));
  out.println();
}



void write_config_area() { sram::write(kCfgAreaStart, reinterpret_cast<const uint8_t*>(&op), sizeof op); }

void print_summary() {
  console::begin_line('I');
  out.print(F("acquisition ended: reason="));
  static const char* const kReasons[] = {"none", "trigger+post-window", "user", "memory-full", "imu-lost"};
  out.print(kReasons[op.stop_reason < 5 ? op.stop_reason : 0]);
  out.print(F(" samples="));
  out.print(op.samples_written);
  out.print(F(" crashed="));
  out.print(op.crashed == kCodeYes ? F("yes") : F("no"));
  if (op.crashed == kCodeYes) {
    out.print(F(" trigger_index="));
    out.print(op.trig_index);
    out.print(F(" trigger_address="));
    out.print(op.trig_mpu_addr);
    out.print(F(" axes=0x"));
    console::print_hex(op.trig_axes, 2);
    out.print(F(" source="));
    out.print(op.trig_source == events::kSrcRollover ? F("rollover") : F("threshold"));
    out.print(F(" tilt_deg="));
    out.print(op.trig_tilt_deg);
  }
  out.println();
  console::begin_line('I');
  out.print(F("health: mag_not_ready="));
  out.print(op.mag_not_ready);
  out.print(F(" mag_overflow="));
  out.print(op.mag_overflow);
  out.print(F(" imu_read_errors="));
  out.print(op.imu_read_errors);
  out.print(F(" drdy_timeouts="));
  out.print(op.drdy_timeouts);
  out.print(F(" i2c_failures="));
  out.print(op.i2c_failures);
  out.print(F(" gps_ok="));
  out.print(gps::stats.sentences_ok);
  out.print(F(" gps_bad="));
  out.print(op.gps_bad);
  out.print(F(" gps_records="));
  out.print(op.gps_records);
  out.print(F(" gps_incomplete="));
  out.print(op.gps_incomplete);
  out.print(F(" gps_orphans="));
  out.print(op.gps_orphans);
  out.print(F(" gps_pps="));
  out.print(op.gps_pps);
  out.print(F(" accel_clipped="));
  out.print(op.clipped);
  out.print(F(" sample_service_us mean="));
  out.print(op.mean_sample_us);
  out.print(F(" max="));
  out.println(op.max_sample_us);
  if (op.mag_overflow) console::warn(F("magnetometer overflow (ST2.HOFL): those samples hold hx=hy=hz=-32768"));
  if (!op.mag_present && op.samples_written) console::warn(F("magnetometer absent: every sample holds hx=hy=hz=-32768"));
  if (op.gps_bad) console::warn(F("GPS: rejected NMEA sentences (checksum/framing/length), see gps_bad"));
  if (op.imu_read_errors) console::warn(F("IMU read errors: those samples hold -32768 on all nine axes"));
}

}  // namespace

void print_settings() {
  console::begin_line('I');
  out.print(F("settings: A="));
  out.print(settings.lim_accel_g);
  out.print(F("g G="));
  out.print(settings.lim_gyro_dps);
  out.print(F("dps P="));
  out.print(settings.post_trigger);
  out.print(F(" M="));
  out.print(settings.stop_when_full ? 1 : 0);
  out.print(F(" E="));
  out.print(settings.ee_copy);
  out.print(F(" D="));
  out.print(settings.dlpf);
  out.print(F(" R="));
  out.println(settings.rollover ? 1 : 0);
}

bool copy_to_eeprom() {
  const uint8_t present = eeprom_ext::probe_all();
  if (present != 0x0F) {
    console::begin_line('E');
    out.print(F("eeprom copy: not all 24AA1025 blocks answer (mask 0x"));
    console::print_hex(present, 1);
    out.println(F("), copying what answers"));
  }
  console::info(F("eeprom copy: 256 kB SRAM -> 24AA1025 pair (page write + read-back verify)"));
  uint8_t page[kEepromPage];
  uint16_t failed = 0;
  for (uint32_t a = 0; a < eeprom_ext::kBytes; a += kEepromPage) {
    wdt_reset();
    const uint8_t blk = uint8_t(((a >> 16) & 1) << 1 | ((a >> 17) & 1));
    if (!(present & (1 << blk))) {
      ++failed;
      continue;
    }
    sram::read(a, page, kEepromPage);
    if (eeprom_ext::write_page(a, page, kEepromPage) != twi::Status::ok) ++failed;
    if ((a & 0x7FFF) == 0 && a) {
      console::begin_line('I');
      out.print(F("eeprom copy: "));
      out.print(a >> 10);
      out.println(F(" kB"));
      lcd::line(2, F("Copia EEPROM    kB"));
      lcd::number(2, 13, a >> 10, 3);
    }
  }
  console::begin_line(failed ? 'E' : 'I');
  out.print(F("eeprom copy: done, pages failed="));
  out.print(failed);
  out.print(F(" verify_retries="));
  out.println(eeprom_ext::stats.verify_failures);
  return failed == 0;
}

bool load_from_eeprom() {
  uint8_t* p = reinterpret_cast<uint8_t*>(&op);
  uint16_t left = sizeof op;
  uint32_t a = kCfgAreaStart;
  while (left) {
    const uint8_t n = left > 128 ? 128 : uint8_t(left);
    if (eeprom_ext::read(a, p, n) != twi::Status::ok) return false;
    p += n;
    a += n;
    left = uint16_t(left - n);
  }
  return op.ext_version == kOpExtVersion;
}

void run() {
  console::info(F("o1 acquisition: power-on calibration, then S or centre button starts"));
  init_record();
  const uint8_t sram_ok = sram::begin();
  if (sram_ok != 3) {
    console::begin_line('E');
    out.print(F("sram: 23LC1024 mode register check failed (mask 0x"));
    console::print_hex(sram_ok, 1);
    out.println(F("): samples written to a missing chip are lost"));
  }
  const uint16_t i2c_fail0 = twi::stats.transfers_failed;
  mpu::data_ready_attach();
  bool imu_ok = bring_up_imu();
  if (imu_ok) {
    const twi::Status ms = mpu::mag_init();
    op.mag_present = mpu::mag_state.present ? 1 : 0;
    op.mag_wia = mpu::mag_state.wia;
    memcpy(op.asa, mpu::mag_state.asa, 3);
    if (ms != twi::Status::ok) {
      console::begin_line('E');
      out.print(F("magnetometer: AK8963 not available at 0x0C ("));
      out.print(twi::status_name(ms));
      out.println(F("): recording without it"));
    }
    ui::lines(F("o1 Coleta de dados"), F("Calibrando..."), F("mantenha parado"));
    poweron_calibration();
  } else {
    console::error(F("imu: not available after retries: no samples can be recorded"));
    op.stop_reason = 4;
  }

  if (imu_ok) {
    console::prompt(F("send S or press the centre button to start acquisition (x aborts)"));
    ui::lines(F("o1 Coleta de dados"), F("Pronto para gravar"), F("Centro: inicia"), F("Esquerda: cancela"));
    console::Event e;
    bool go = false;
    while (true) {
      wdt_reset();
      if (console::poll(&e)) {
        if (e.kind == console::Kind::start || (e.kind == console::Kind::button && e.arg == console::kBtnCenter)) {
          go = true;
          break;
        }
        if (e.kind == console::Kind::stop || (e.kind == console::Kind::button && e.arg == console::kBtnLeft)) break;
      }
      gps::poll_idle();  // keep the fields current for the trigger record
      power::idle();
    }
    if (!go) {
      console::info(F("o1 aborted before start"));
      ui::lines(F("o1 Coleta de dados"), F("cancelada"));
      mpu::data_ready_detach();
      return;
    }
    const int16_t lim_a = int16_t(int32_t(settings.lim_accel_g) * kOpAccelLsbPerG);  // counts
    static_assert(kOpGyroFs == 3 && kOpAccelFs == 3, "threshold and rollover scaling assume +-16 g / +-2000 dps");
    const int16_t acc0[3] = {op.pc_mean[0], op.pc_mean[1], op.pc_mean[2]};
    const int16_t gyr0[3] = {op.pc_mean[4], op.pc_mean[5], op.pc_mean[6]};
    rollover::begin(acc0, gyr0);
    DeltaV dv;
    dv.begin(acc0);
    float dv_max2 = 0;
    const int16_t lim_g = int16_t(int32_t(settings.lim_gyro_dps) * 164 / 10);  // 16.4 LSB/dps
    console::info(F("acquisition started"));
    leds::set(leds::kEvent, false);
    ui::status_begin();
    lcd::flush();   // the frame is on the glass before sampling; from here a few bytes per sample
    lcd::grant(0);
    char count[8] = "      0";
    console::flush();
    gps::begin_recording();
    leds::set(leds::kRecord, true);
    uint32_t addr = kMpuAreaStart;
    uint32_t written = 0;
    uint16_t post_left = 0;
    bool triggered = false;
    uint16_t consecutive_timeouts = 0;
    uint32_t duty_sum_us = 0;
    uint32_t duty_n = 0;
    mpu::Raw raw = {{0, 0, 0, 0, 0, 0, 0}};
    mpu::data_ready_clear();  // also releases the latch held since the prompt: sample 0 = next tick
    while (true) {
      wdt_reset();
      if (!mpu::data_ready_wait(30)) {
        ++op.drdy_timeouts;
        if (++consecutive_timeouts >= 100) {  // 1 s without data-ready: try to revive the IMU
          console::error(F("imu: no data-ready for 1 s, reconfiguring"));
          if (!bring_up_imu()) {
            op.stop_reason = 4;
            break;
          }
          consecutive_timeouts = 0;
        }
        if (console::stop_requested(true)) {
          op.user_break = kCodeYes;
          op.stop_reason = 2;
          break;
        }
        continue;
      }
      consecutive_timeouts = 0;
      const uint32_t t0 = micros();
      const uint32_t edges = mpu::data_ready_edges();
      uint8_t is;
      int16_t rec[9];
      const bool imu_ok = mpu::read_sample(&raw, &is) == twi::Status::ok;
      if (imu_ok) {
        rec[0] = raw.v[0];
        rec[1] = raw.v[1];
        rec[2] = raw.v[2];
        rec[3] = raw.v[4];
        rec[4] = raw.v[5];
        rec[5] = raw.v[6];
      } else {
        ++op.imu_read_errors;
        for (uint8_t k = 0; k < 6; ++k) rec[k] = kInvalid;
      }
      mag_for_record(&rec[6]);
      sram::write(addr, reinterpret_cast<const uint8_t*>(rec), kMpuRecordBytes);  // AVR = little-endian
      bool roll = false;
      if (imu_ok) {
        roll = rollover::update(&rec[0], &rec[3]) && settings.rollover;
        dv.add(&rec[0]);
        // Near full scale (>= 98 %): the MPU's DLPF follows the ADC, so a clipped pulse is
        // smoothed to just below the rail (the rig's model and the silicon alike).
        for (uint8_t k = 0; k < 3; ++k)
          if (abs16(rec[k]) >= kClipCounts) {
            if (op.clipped < 0xFFFF) ++op.clipped;
            break;
          }
      }
      if (triggered) {
        const float m2 = dv.magnitude2();
        if (m2 > dv_max2) dv_max2 = m2;
      }
      if (!triggered && imu_ok) {  // a saturated -32768 from a good read still counts
        uint8_t axes = 0;
        for (uint8_t k = 0; k < 3; ++k) {
          if (abs16(rec[k]) > lim_a) axes |= uint8_t(1 << k);
          if (abs16(rec[3 + k]) > lim_g) axes |= uint8_t(8 << k);
        }
        if (axes || roll) {
          triggered = true;
          op.trig_source = axes ? events::kSrcThreshold : events::kSrcRollover;
          op.trig_tilt_deg = int16_t(rollover::tilt_deg() + 0.5f);
          op.trig_rate_dps = int16_t(rollover::rate_dps() + 0.5f);
          dv_max2 = dv.magnitude2();
          post_left = settings.post_trigger;
          op.crashed = kCodeYes;
          op.trig_mpu_addr = addr;
          op.trig_index = written;
          op.trig_temp_raw = raw.v[3];
          op.trig_axes = axes;
          for (uint8_t k = 0; k < 6; ++k) op.trig_axis[k] = (axes & (1 << k)) ? kCodeYes : kCodeNo;
          op.trig_gps_addr = gps::stats.records ? gps::last_record_addr() : 0xFFFFFFFFUL;
          strncpy(op.crash_date, gps::date_ddmmyy(), sizeof op.crash_date - 1);
          strncpy(op.crash_time, gps::time_hhmmss(), sizeof op.crash_time - 1);
          leds::set(leds::kEvent, true);
        }
      }
      op.last_mpu_addr = addr;
      ++written;
      count_up(count);
      addr += kMpuRecordBytes;
      if (addr >= kMpuAreaEnd) addr = kMpuAreaStart;
      const uint32_t dt = micros() - t0;
      duty_sum_us += dt;
      ++duty_n;
      if (dt > op.max_sample_us) op.max_sample_us = uint16_t(dt > 65535 ? 65535 : dt);
      // The LCD refresh only in samples without GPS parsing (the costliest, README "Resource
      // use") and without rollover soft-float work.
      const bool integrated = imu_ok && rollover::last_was_integration();
      if (gps::poll(op.last_mpu_addr, written - 1, edges, false, integrated) || !imu_ok ||
          !rollover::last_was_light()) {
        lcd::grant(0);
      } else {
        ui::status_tick(op, written, triggered, count);
        lcd::grant(kLcdBytesPerSample);
      }
      if (triggered) {
        if (post_left == 0) {
          op.stop_reason = 1;
          break;
        }
        --post_left;
      }
      if (settings.stop_when_full && written >= kMpuRecords) {
        op.stop_reason = 3;
        break;
      }
      if (console::stop_requested(true)) {  // x, S or any button: the user ends the recording
        op.user_break = kCodeYes;
        op.stop_reason = 2;
        break;
      }
    }
    lcd::grant(0);  // nothing in the end-of-acquisition period
    leds::set(leds::kRecord, false);
    gps::end_recording(op.last_mpu_addr);
    op.peak_tilt_deg = int16_t(rollover::peak_tilt_deg() + 0.5f);
    op.delta_v_x10 = DeltaV::to_kmh_x10(dv_max2);
    op.samples_written = written;
    op.first_mpu_addr = written >= kMpuRecords ? addr : kMpuAreaStart;
    op.mean_sample_us = duty_n ? uint16_t(duty_sum_us / duty_n) : 0;
  }
  mpu::data_ready_detach();
  op.gps_records = gps::stats.records;
  op.gps_next_addr = gps::next_record_addr();
  op.gps_bad = gps::stats.sentences_bad;
  op.gps_ok = gps::stats.sentences_ok;
  op.gps_incomplete = gps::stats.incomplete;
  op.gps_orphans = gps::stats.orphans;
  op.gps_pps = gps::stats.pps_edges;
  op.i2c_failures = uint16_t(twi::stats.transfers_failed - i2c_fail0);
  write_config_area();
  print_summary();
  lcd::grant(lcd::kUnlimited);
  // After the summary line (the end of the rig's duty window): EEPROM writes busy-wait.
  if (op.crashed == kCodeYes) {
    record_event();
    write_config_area();
    leds::set(leds::kEvent, op.lock_reason != events::kNotLocked ? leds::Mode::blink : leds::Mode::on);
  }
  ui::result(op);

  const bool crashed = op.crashed == kCodeYes;
  const bool want_copy = settings.ee_copy == 2 || (settings.ee_copy == 1 && crashed);
  if (want_copy && events::device.copy_locked) {
    // The pair holds a locked event: never overwritten (README "Events and locking").
    op.ee_copy = 4;
    op.copy_kept = 1;
    console::begin_line('W');
    out.print(F("eeprom copy: skipped, the 24AA1025 pair holds locked event "));
    out.println(events::device.copy_event);
  } else if (want_copy) {
    op.ee_copy = copy_to_eeprom() ? 1 : 2;
    if (op.ee_copy == 1) events::set_copy(op.event_number, op.lock_reason != events::kNotLocked);
  } else {
    op.ee_copy = 3;
    console::info(F("eeprom copy: skipped (no crash, or E0)"));
  }
  write_config_area();
  ui::result(op);
  console::info(F("dump follows"));
  dump::full(op, dump::Source::sram);
  ui::dump_state(true);
}

}  // namespace acq
