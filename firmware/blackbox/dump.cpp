#include "dump.h"

#include <avr/eeprom.h>
#include <avr/wdt.h>
#include <string.h>
#include <util/crc16.h>

#include "console.h"
#include "defs.h"
#include "events.h"
#include "ext_eeprom.h"
#include "gps.h"
#include "rollover.h"
#include "spi_sram.h"

namespace dump {

namespace {

using console::out;

// One record line: payload accumulated with its CRC, then " *HHHH" and LF.
class Line {
 public:
  void begin() {
    crc_ = 0xFFFF;
    empty_ = true;
  }
  void ch(char c) {
    crc_ = _crc_xmodem_update(crc_, uint8_t(c));  // poly 0x1021, MSB first; init 0xFFFF = CCITT-FALSE
    out.write(uint8_t(c));
  }
  void lit(char c) {  // a character of the first token
    ch(c);
    empty_ = false;
  }
  void str(const char* s) {
    sep();
    while (*s) ch(*s++);
  }
  void pstr(const __FlashStringHelper* fs) {
    sep();
    const char* p = reinterpret_cast<const char*>(fs);
    for (char c = char(pgm_read_byte(p)); c; c = char(pgm_read_byte(++p))) ch(c);
  }
  void i32(int32_t v) {
    sep();
    char buf[12];
    uint8_t n = 0;
    uint32_t u = v < 0 ? uint32_t(-(v + 1)) + 1 : uint32_t(v);
    do {
      buf[n++] = char('0' + u % 10);
      u /= 10;
    } while (u);
    if (v < 0) ch('-');
    while (n) ch(buf[--n]);
  }
  void u32(uint32_t v) {
    sep();
    char buf[11];
    uint8_t n = 0;
    do {
      buf[n++] = char('0' + v % 10);
      v /= 10;
    } while (v);
    while (n) ch(buf[--n]);
  }
  // A text/token field: printable, NUL-terminated inside max bytes; "-" when empty. Spaces are
  // kept inside text but not at either end; tokens (no_space) stop at the first space.
  void text(const uint8_t* p, uint8_t max, bool no_space) {
    uint8_t n = 0;
    while (n < max && p[n] >= 0x20 && p[n] <= 0x7E && !(no_space && p[n] == ' ')) ++n;
    uint8_t b = 0;
    while (b < n && p[b] == ' ') ++b;
    while (n > b && p[n - 1] == ' ') --n;
    sep();
    if (n == b) {
      ch('-');
      return;
    }
    for (uint8_t i = b; i < n; ++i) ch(char(p[i]));
  }
  void end() {
    out.write(' ');
    out.write('*');
    console::print_hex(crc_, 4);
    out.write('\n');
    ++count_;
    wdt_reset();
  }
  uint32_t count_ = 0;

 private:
  void sep() {
    if (!empty_) ch(' ');
    empty_ = false;
  }
  uint16_t crc_ = 0xFFFF;
  bool empty_ = true;
};

Line g_line;

void section_begin(char s) {
  out.write('#');
  out.write('[');
  out.write(uint8_t(s));
  out.write('\n');
  g_line.count_ = 0;
}

void section_end(char s) {
  const uint32_t n = g_line.count_;
  g_line.begin();
  g_line.lit(s);
  g_line.lit(']');
  g_line.lit('#');
  g_line.u32(n);
  g_line.end();
}

void field_i(const __FlashStringHelper* name, int32_t v) {
  g_line.begin();
  g_line.pstr(name);
  g_line.i32(v);
  g_line.end();
}
void field_u(const __FlashStringHelper* name, uint32_t v) {
  g_line.begin();
  g_line.pstr(name);
  g_line.u32(v);
  g_line.end();
}
void field_text(const __FlashStringHelper* name, const void* p, uint8_t max) {
  g_line.begin();
  g_line.pstr(name);
  g_line.text(static_cast<const uint8_t*>(p), max, false);
  g_line.end();
}
int32_t addr_or_none(uint32_t a, bool valid) { return valid ? int32_t(a) : -1; }

// A 24-bit sample number of a GPS record, widened against the acquisition's last sample (the GPS
// ring spans minutes, far less than the 46 h after which 24 bits wrap).
int32_t sample24(const OpRecord& op, const uint8_t* p) {
  const uint32_t s = uint32_t(p[0]) | (uint32_t(p[1]) << 8) | (uint32_t(p[2]) << 16);
  const uint32_t last = op.samples_written ? op.samples_written - 1 : 0;
  return int32_t((last - ((last - s) & 0xFFFFFFUL)) & 0x7FFFFFFFUL);
}

void read_bytes(Source src, uint32_t addr, uint8_t* buf, uint8_t n) {
  if (src == Source::sram) {
    sram::read(addr, buf, n);
    return;
  }
  // 24AA1025 sequential reads stay inside one 64 kB block: split a record that crosses one.
  const uint32_t block_end = (addr | 0xFFFFUL) + 1;
  const uint8_t k = (addr + n > block_end) ? uint8_t(block_end - addr) : n;
  if (eeprom_ext::read(addr, buf, k) != twi::Status::ok) memset(buf, 0xFF, k);
  if (k < n && eeprom_ext::read(block_end, buf + k, uint8_t(n - k)) != twi::Status::ok) memset(buf + k, 0xFF, n - k);
}

}  // namespace

void version_line() { out.print(F("#[bbx 2]#\n")); }
void end_marker() {
  out.print(F("#[end]#\n"));
  console::flush();
}

bool factory_section() {
  FactoryRecord f;
  eeprom_read_block(&f, reinterpret_cast<const void*>(0), sizeof f);
  if (f.ok != kCodeYes && f.ok != kCodeNo) return false;
  section_begin('f');
  field_u(F("factory_calibrated"), f.ok);
  field_text(F("date"), f.date, 13);
  field_text(F("place"), f.place, 31);
  field_text(F("gravity_standard_text"), f.g_standard, 15);
  field_text(F("gravity_local_text"), f.g_local, 15);
  field_i(F("gravity_standard_bin"), f.g_standard_milli);
  field_i(F("gravity_local_bin"), f.g_local_milli);
  field_u(F("who_am_i"), f.who_am_i & 0xFF);
  field_u(F("sample_rate_hz"), f.rate_hz);
  field_u(F("dlpf_cfg"), f.dlpf & 0xFF);
  field_u(F("sample_count"), f.count);
  field_u(F("accel_fs_code"), f.accel_fs & 0xFF);
  field_u(F("gyro_fs_code"), f.gyro_fs & 0xFF);
  static const char n_mean[] PROGMEM = "mean_ax_raw\0mean_ay_raw\0mean_az_raw\0mean_temp_raw\0mean_gx_raw\0mean_gy_raw\0mean_gz_raw\0";
  static const char n_sum[] PROGMEM = "sum_ax_raw\0sum_ay_raw\0sum_az_raw\0sum_temp_raw\0sum_gx_raw\0sum_gy_raw\0sum_gz_raw\0";
  static const char n_first[] PROGMEM = "first_ax_raw\0first_ay_raw\0first_az_raw\0first_temp_raw\0first_gx_raw\0first_gy_raw\0first_gz_raw\0";
  static const char n_last[] PROGMEM = "last_ax_raw\0last_ay_raw\0last_az_raw\0last_temp_raw\0last_gx_raw\0last_gy_raw\0last_gz_raw\0";
  // Walks a PROGMEM list of NUL-separated names.
  auto names = [](const char* list, uint8_t i) {
    const char* p = list;
    while (i--) {
      while (pgm_read_byte(p)) ++p;
      ++p;
    }
    return reinterpret_cast<const __FlashStringHelper*>(p);
  };
  for (uint8_t i = 0; i < 7; ++i) field_i(names(n_mean, i), f.mean[i]);
  for (uint8_t i = 0; i < 7; ++i) field_i(names(n_sum, i), f.sum[i]);
  for (uint8_t i = 0; i < 7; ++i) field_i(names(n_first, i), f.first[i]);
  for (uint8_t i = 0; i < 7; ++i) field_i(names(n_last, i), f.last[i]);
  field_u(F("imu_self_test_passed"), f.st_ok);
  static const char n_off[] PROGMEM = "st_off_ax_raw\0st_off_ay_raw\0st_off_az_raw\0st_off_gx_raw\0st_off_gy_raw\0st_off_gz_raw\0";
  static const char n_on[] PROGMEM = "st_on_ax_raw\0st_on_ay_raw\0st_on_az_raw\0st_on_gx_raw\0st_on_gy_raw\0st_on_gz_raw\0";
  static const char n_code[] PROGMEM = "st_code_ax\0st_code_ay\0st_code_az\0st_code_gx\0st_code_gy\0st_code_gz\0";
  static const char n_res[] PROGMEM = "st_result_ax\0st_result_ay\0st_result_az\0st_result_gx\0st_result_gy\0st_result_gz\0";
  for (uint8_t i = 0; i < 6; ++i) field_i(names(n_off, i), f.st_off[i]);
  for (uint8_t i = 0; i < 6; ++i) field_i(names(n_on, i), f.st_on[i]);
  for (uint8_t i = 0; i < 6; ++i) field_u(names(n_code, i), uint16_t(f.st_reg[i]) & 0xFF);
  for (uint8_t i = 0; i < 6; ++i) field_i(names(n_res, i), f.st_tol[i]);
  field_u(F("mag_calibrated"), f.mag_ok);
  field_u(F("mag_self_test_passed"), f.sth_ok);
  field_i(F("mag_st_hx_raw"), f.sth[0]);
  field_i(F("mag_st_hy_raw"), f.sth[1]);
  field_i(F("mag_st_hz_raw"), f.sth[2]);
  field_u(F("asa_x"), uint16_t(f.asa[0]) & 0xFF);
  field_u(F("asa_y"), uint16_t(f.asa[1]) & 0xFF);
  field_u(F("asa_z"), uint16_t(f.asa[2]) & 0xFF);
  field_i(F("mag_offset_hx_x10"), f.h_off_x10[0]);
  field_i(F("mag_offset_hy_x10"), f.h_off_x10[1]);
  field_i(F("mag_offset_hz_x10"), f.h_off_x10[2]);
  field_i(F("mag_scale_hx_x10"), f.h_scale_x10[0]);
  field_i(F("mag_scale_hy_x10"), f.h_scale_x10[1]);
  field_i(F("mag_scale_hz_x10"), f.h_scale_x10[2]);
  static const char n_six[] PROGMEM = "six_x_up_raw\0six_x_down_raw\0six_y_up_raw\0six_y_down_raw\0six_z_up_raw\0six_z_down_raw\0";
  static const char n_mm[] PROGMEM = "mag_min_hx_raw\0mag_max_hx_raw\0mag_min_hy_raw\0mag_max_hy_raw\0mag_min_hz_raw\0mag_max_hz_raw\0";
  for (uint8_t i = 0; i < 6; ++i) field_i(names(n_six, i), f.six_point[i]);
  for (uint8_t i = 0; i < 6; ++i) field_i(names(n_mm, i), f.h_minmax[i]);
  section_end('f');
  return true;
}

void poweron_section(const OpRecord& op) {
  section_begin('l');
  field_u(F("power_on_calibrated"), op.ok);
  field_u(F("crashed"), op.crashed);
  field_u(F("imu_self_test_passed"), op.st_ok);
  field_u(F("mag_self_test_passed"), op.sth_ok);
  field_u(F("factory_calibration_present"), op.cf_ok);
  field_u(F("mag_factory_calibration_present"), op.cfh_ok);
  field_u(F("cal_smplrt_div"), op.pc_rate_div & 0xFF);
  field_u(F("cal_dlpf_cfg"), op.pc_dlpf & 0xFF);
  field_u(F("cal_accel_fs_code"), op.pc_accel_fs & 0xFF);
  field_u(F("cal_gyro_fs_code"), op.pc_gyro_fs & 0xFF);
  field_u(F("cal_count_ag"), op.pc_count_ag);
  field_i(F("cal_mean_ax_raw"), op.pc_mean[0]);
  field_i(F("cal_mean_ay_raw"), op.pc_mean[1]);
  field_i(F("cal_mean_az_raw"), op.pc_mean[2]);
  field_i(F("cal_mean_temp_raw"), op.pc_mean[3]);
  field_i(F("cal_mean_gx_raw"), op.pc_mean[4]);
  field_i(F("cal_mean_gy_raw"), op.pc_mean[5]);
  field_i(F("cal_mean_gz_raw"), op.pc_mean[6]);
  field_u(F("cal_count_mag"), op.pc_count_mag);
  field_u(F("cal_mag_cntl1"), op.pc_mag_cntl1 & 0xFF);
  field_i(F("cal_mean_hx_raw"), op.pc_h[0]);
  field_i(F("cal_mean_hy_raw"), op.pc_h[1]);
  field_i(F("cal_mean_hz_raw"), op.pc_h[2]);
  field_u(F("op_smplrt_div"), op.op_rate_div & 0xFF);
  field_u(F("op_dlpf_cfg"), op.op_dlpf & 0xFF);
  field_u(F("op_accel_fs_code"), op.op_accel_fs & 0xFF);
  field_u(F("op_gyro_fs_code"), op.op_gyro_fs & 0xFF);
  field_u(F("op_mag_cntl1"), op.op_mag_cntl1 & 0xFF);
  field_u(F("trigger_limit_ax_g"), uint16_t(op.lim[0]));
  field_u(F("trigger_limit_ay_g"), uint16_t(op.lim[1]));
  field_u(F("trigger_limit_az_g"), uint16_t(op.lim[2]));
  field_u(F("trigger_limit_gx_dps"), uint16_t(op.lim[3]));
  field_u(F("trigger_limit_gy_dps"), uint16_t(op.lim[4]));
  field_u(F("trigger_limit_gz_dps"), uint16_t(op.lim[5]));
  const bool crashed = op.crashed == kCodeYes;
  field_i(F("trigger_mpu_address"), addr_or_none(op.trig_mpu_addr, crashed));
  field_i(F("trigger_gps_address"), addr_or_none(op.trig_gps_addr, crashed && op.trig_gps_addr != 0xFFFFFFFFUL));
  field_i(F("trigger_temp_raw"), op.trig_temp_raw);
  field_u(F("trigger_fired_ax"), op.trig_axis[0]);
  field_u(F("trigger_fired_ay"), op.trig_axis[1]);
  field_u(F("trigger_fired_az"), op.trig_axis[2]);
  field_u(F("trigger_fired_gx"), op.trig_axis[3]);
  field_u(F("trigger_fired_gy"), op.trig_axis[4]);
  field_u(F("trigger_fired_gz"), op.trig_axis[5]);
  field_u(F("interrupted_by_user"), op.user_break);
  field_i(F("last_mpu_address"), addr_or_none(op.last_mpu_addr, op.samples_written > 0));
  field_text(F("crash_date"), op.crash_date, 7);
  field_text(F("crash_time"), op.crash_time, 11);
  // format 2
  field_text(F("firmware_version"), BBX_FW_VERSION, 11);
  field_i(F("device_serial"), op.serial == 0xFFFFFFFFUL ? -1 : int32_t(op.serial & 0x7FFFFFFFUL));
  field_u(F("event_number"), op.event_number);
  field_u(F("event_counter"), op.event_counter);
  field_u(F("trigger_source"), op.trig_source);
  field_u(F("trigger_rollover_tilt_deg"), op.rollover_on ? uint16_t(rollover::kTiltCriticalDeg) : 0);
  field_u(F("trigger_rollover_rate_dps"), op.rollover_on ? uint16_t(rollover::kRate0Dps) : 0);
  field_i(F("trigger_tilt_deg"), op.trig_tilt_deg);
  field_i(F("trigger_tilt_rate_dps"), op.trig_rate_dps);
  field_i(F("peak_tilt_deg"), op.peak_tilt_deg);
  field_u(F("delta_v_kmh_x10"), op.delta_v_x10);
  field_u(F("accel_clipped_samples"), op.clipped);
  field_u(F("event_locked"), op.lock_reason != events::kNotLocked ? kCodeYes : kCodeNo);
  field_u(F("lock_reason"), op.lock_reason);
  field_u(F("imu_self_test"), op.imu_st);
  field_u(F("mag_self_test"), op.mag_st);
  section_end('l');
}

void mpu_section(const OpRecord& op, Source src) {
  const bool any = op.samples_written > 0;
  const bool crashed = op.crashed == kCodeYes;
  section_begin('m');
  field_u(F("sample_period_us"), 1000UL * (1UL + (op.op_rate_div & 0xFF)));
  field_u(F("smplrt_div"), op.op_rate_div & 0xFF);
  field_u(F("gyro_dlpf_cfg"), op.op_dlpf & 0xFF);
  field_u(F("accel_dlpf_cfg"), op.op_dlpf & 0xFF);  // the firmware writes the same code to both
  field_u(F("accel_fs_code"), op.op_accel_fs & 0xFF);
  field_u(F("gyro_fs_code"), op.op_gyro_fs & 0xFF);
  field_u(F("mag_bits"), (op.op_mag_cntl1 & 0x10) ? 16 : 14);
  field_u(F("mag_mode"), op.op_mag_cntl1 & 0x0F);
  field_u(F("asa_x"), op.asa[0]);
  field_u(F("asa_y"), op.asa[1]);
  field_u(F("asa_z"), op.asa[2]);
  field_u(F("record_bytes"), kMpuRecordBytes);
  field_u(F("ring_start_address"), kMpuAreaStart);
  field_u(F("ring_end_address"), kMpuAreaEnd);
  field_i(F("first_address"), addr_or_none(op.first_mpu_addr, any));
  field_i(F("last_address"), addr_or_none(op.last_mpu_addr, any));
  field_i(F("trigger_address"), addr_or_none(op.trig_mpu_addr, crashed));
  const uint32_t n = op.samples_written >= kMpuRecords ? kMpuRecords : op.samples_written;
  field_u(F("first_sample_number"), op.samples_written - n);  // format 2
  if (any) {
    uint32_t a = op.first_mpu_addr;
    uint8_t rec[kMpuRecordBytes];
    for (uint32_t i = 0; i < n; ++i) {
      read_bytes(src, a, rec, kMpuRecordBytes);
      g_line.begin();
      g_line.u32((a - kMpuAreaStart) / kMpuRecordBytes);
      g_line.u32(a);
      for (uint8_t k = 0; k < 9; ++k) g_line.i32(int16_t(uint16_t(rec[2 * k]) | (uint16_t(rec[2 * k + 1]) << 8)));
      g_line.end();
      a += kMpuRecordBytes;
      if (a >= kMpuAreaEnd) a = kMpuAreaStart;
    }
  }
  section_end('m');
}

void gps_section(const OpRecord& op, Source src) {
  const uint16_t n = op.gps_records >= kGpsRecords ? kGpsRecords : op.gps_records;
  const uint32_t last = n ? (op.gps_next_addr == kGpsAreaStart ? kGpsAreaEnd : op.gps_next_addr) - kGpsRecordBytes : 0;
  const uint32_t first = n == 0 ? 0 : (op.gps_records >= kGpsRecords ? op.gps_next_addr : kGpsAreaStart);
  section_begin('g');
  field_u(F("record_bytes"), kGpsRecordBytes);
  field_u(F("ring_start_address"), kGpsAreaStart);
  field_u(F("ring_end_address"), kGpsAreaEnd);
  field_i(F("first_address"), addr_or_none(first, n > 0));
  field_i(F("last_address"), addr_or_none(last, n > 0));
  uint8_t r[kGpsRecordBytes];
  uint32_t a = first;
  for (uint16_t i = 0; i < n; ++i) {
    // Two reads of 64: the EEPROM path reads at most 128 bytes inside one block.
    read_bytes(src, a, r, 64);
    read_bytes(src, a + 64, r + 64, 64);
    // GPS_ADR_SRAM: 5 hex digits; anything else (e.g. "FFFFF" = none) prints -1.
    int32_t mpu = 0;
    for (uint8_t k = 0; k < 5 && mpu >= 0; ++k) {
      const char c = char(r[gpsoff::MPU_ADDR + k]);
      const int8_t v = (c >= '0' && c <= '9') ? int8_t(c - '0') : (c >= 'A' && c <= 'F') ? int8_t(c - 'A' + 10) : -1;
      mpu = v < 0 ? -1 : (mpu << 4) | v;
    }
    if (mpu >= int32_t(kMpuAreaEnd)) mpu = -1;
    g_line.begin();
    g_line.u32((a - kGpsAreaStart) / kGpsRecordBytes);
    g_line.u32(a);
    g_line.i32(mpu);
    struct Slot {
      uint8_t off, max;
    };
    static const Slot kSlots[] = {
        {gpsoff::STATUS, 1},   {gpsoff::TIME, 10},  {gpsoff::DATE, 6},      {gpsoff::LAT, 10},
        {gpsoff::NS, 1},       {gpsoff::LON, 11},   {gpsoff::EW, 1},        {gpsoff::SPEED_KN, 7},
        {gpsoff::COURSE, 7},   {gpsoff::PDOP, 5},   {gpsoff::HDOP, 5},      {gpsoff::VDOP, 5},
        {gpsoff::SPEED_KMH, 6}, {gpsoff::SPEED_UNIT, 1}, {gpsoff::FIX, 1}, {gpsoff::SATS, 2},
        {gpsoff::ALT, 6},      {gpsoff::ALT_UNIT, 1}};
    for (const Slot& s : kSlots) g_line.text(&r[s.off], s.max, true);
    // format 2: sentence mask, the sample number at each sentence's '$' (-1: absent), PPS stamp.
    const uint8_t mask = r[gpsoff::MASK];
    g_line.u32(mask);
    static const uint8_t kAt[] = {gpsoff::AT_RMC, gpsoff::AT_VTG, gpsoff::AT_GGA, gpsoff::AT_GSA, gpsoff::PPS_SAMPLE};
    static const uint8_t kBit[] = {gps::kRmc, gps::kVtg, gps::kGga, gps::kGsa, gps::kPps};
    for (uint8_t k = 0; k < 5; ++k) g_line.i32((mask & kBit[k]) ? sample24(op, &r[kAt[k]]) : -1);
    g_line.i32((mask & gps::kPps) ? int32_t(uint16_t(r[gpsoff::PPS_US]) | (uint16_t(r[gpsoff::PPS_US + 1]) << 8)) : -1);
    g_line.end();
    a += kGpsRecordBytes;
    if (a >= kGpsAreaEnd) a = kGpsAreaStart;
  }
  section_end('g');
}

void health_section(const OpRecord& op) {
  section_begin('h');
  field_u(F("samples_written"), op.samples_written);
  field_u(F("mag_present"), op.mag_present);
  field_u(F("mag_not_ready"), op.mag_not_ready);
  field_u(F("mag_overflow"), op.mag_overflow);
  field_u(F("imu_read_errors"), op.imu_read_errors);
  field_u(F("drdy_timeouts"), op.drdy_timeouts);
  field_u(F("i2c_failures"), op.i2c_failures);
  field_u(F("gps_sentences_ok"), op.gps_ok);
  field_u(F("gps_sentences_bad"), op.gps_bad);
  field_u(F("gps_records"), op.gps_records);
  field_u(F("gps_records_incomplete"), op.gps_incomplete);
  field_u(F("gps_sentences_orphaned"), op.gps_orphans);
  field_u(F("gps_pps_edges"), op.gps_pps);
  field_u(F("sample_service_mean_us"), op.mean_sample_us);
  field_u(F("sample_service_max_us"), op.max_sample_us);
  field_u(F("stop_reason"), op.stop_reason);
  field_u(F("eeprom_copy"), op.ee_copy);
  field_u(F("reset_cause"), op.reset_cause);
  section_end('h');
}

void events_section() {
  section_begin('e');
  field_u(F("event_counter"), events::device.event_counter);
  field_u(F("table_slots"), events::kEventSlots);
  field_u(F("copy_event"), events::device.copy_event);
  field_u(F("copy_locked"), events::device.copy_locked);
  events::EventEntry e;
  for (uint8_t i = 0; i < events::kEventSlots; ++i) {
    if (!events::read_entry(i, &e)) continue;
    g_line.begin();
    g_line.u32(i);
    g_line.u32(e.number);
    g_line.u32(e.source);
    g_line.u32(e.lock_reason);
    g_line.u32(e.delta_v_x10);
    g_line.i32(e.tilt_deg);
    g_line.u32(e.clipped);
    g_line.u32(e.samples);
    g_line.u32(e.trigger_index);
    g_line.text(reinterpret_cast<const uint8_t*>(e.date), 6, true);
    g_line.text(reinterpret_cast<const uint8_t*>(e.time), 10, true);
    g_line.end();
  }
  section_end('e');
}

void full(const OpRecord& op, Source src) {
  version_line();
  if (!factory_section()) console::warn(F("no factory calibration in the internal EEPROM: section f omitted"));
  poweron_section(op);
  health_section(op);
  events_section();
  mpu_section(op, src);
  gps_section(op, src);
  end_marker();
}

}  // namespace dump
