#include "mpu9250.h"

#include <Arduino.h>
#include <avr/wdt.h>
#include <math.h>

#include "defs.h"
#include "power.h"

namespace mpu {

MagState mag_state = {false, 0, {128, 128, 128}};

namespace {

volatile bool g_drdy = false;
volatile uint32_t g_edges = 0;

void on_data_ready() {
  g_drdy = true;
  g_edges = g_edges + 1;
}

constexpr uint8_t kAttempts = 3;

twi::Status read_regs_retry(uint8_t addr, uint8_t reg, uint8_t* r, uint8_t n) {
  twi::Status s = twi::Status::ok;
  for (uint8_t i = 0; i < kAttempts; ++i) {
    s = twi::read_regs(addr, reg, r, n);
    if (s == twi::Status::ok) break;
  }
  return s;
}

twi::Status write_retry(uint8_t addr, uint8_t reg, uint8_t v) {
  twi::Status s = twi::Status::ok;
  for (uint8_t i = 0; i < kAttempts; ++i) {
    s = twi::write_reg(addr, reg, v);
    if (s == twi::Status::ok) break;
  }
  return s;
}

inline int16_t be16(const uint8_t* p) { return int16_t((uint16_t(p[0]) << 8) | p[1]); }
inline int16_t le16(const uint8_t* p) { return int16_t((uint16_t(p[1]) << 8) | p[0]); }

// Mean of n samples of ax ay az gx gy gz taken at data-ready; false on a bus or INT failure.
bool mean6(uint16_t n, int16_t out[6], twi::Status* st) {
  int32_t sum[6] = {0, 0, 0, 0, 0, 0};
  Raw raw;
  uint8_t is;
  data_ready_clear();
  for (uint16_t i = 0; i < n; ++i) {
    wdt_reset();
    if (!data_ready_wait(50)) {
      *st = twi::Status::timeout;
      return false;
    }
    *st = read_sample(&raw, &is);
    if (*st != twi::Status::ok) return false;
    sum[0] += raw.v[0];
    sum[1] += raw.v[1];
    sum[2] += raw.v[2];
    sum[3] += raw.v[4];
    sum[4] += raw.v[5];
    sum[5] += raw.v[6];
  }
  for (uint8_t j = 0; j < 6; ++j) out[j] = int16_t(sum[j] / int32_t(n));
  return true;
}

}  // namespace

twi::Status write_reg(uint8_t reg, uint8_t value) { return write_retry(kMpuAddr, reg, value); }

bool who_am_i(uint8_t* who, twi::Status* st) {
  *who = 0;
  *st = read_regs_retry(kMpuAddr, reg::WHO_AM_I, who, 1);
  return *st == twi::Status::ok && (*who == kMpuWhoAmI6500 || *who == kMpuWhoAmIAlt);
}

twi::Status configure(const ImuConfig& cfg) {
  twi::Status s;
  // Thesis B.2: wake, clock = gyro PLL, wait 200 ms for the PLL.
  if ((s = write_reg(reg::PWR_MGMT_1, 0x01)) != twi::Status::ok) return s;
  power::delay_ms(200);
  if ((s = write_reg(reg::PWR_MGMT_2, 0x00)) != twi::Status::ok) return s;  // all axes on
  if ((s = write_reg(reg::GYRO_CONFIG, uint8_t(cfg.gyro_fs << 3))) != twi::Status::ok) return s;
  if ((s = write_reg(reg::ACCEL_CONFIG, uint8_t(cfg.accel_fs << 3))) != twi::Status::ok) return s;
  if ((s = write_reg(reg::CONFIG, cfg.dlpf & 0x07)) != twi::Status::ok) return s;
  if ((s = write_reg(reg::ACCEL_CONFIG_2, cfg.dlpf & 0x07)) != twi::Status::ok) return s;
  if ((s = write_reg(reg::SMPLRT_DIV, cfg.smplrt_div)) != twi::Status::ok) return s;
  if ((s = write_reg(reg::USER_CTRL, 0x00)) != twi::Status::ok) return s;  // I2C master off
  if ((s = write_reg(reg::INT_PIN_CFG, kIntPinCfg)) != twi::Status::ok) return s;
  if ((s = write_reg(reg::INT_ENABLE, kIntEnable)) != twi::Status::ok) return s;
  uint8_t is;
  return read_int_status(&is);  // clear a stale latch so the next sample gives a fresh edge
}

twi::Status read_int_status(uint8_t* s) { return read_regs_retry(kMpuAddr, reg::INT_STATUS, s, 1); }

twi::Status read_sample(Raw* out, uint8_t* int_status) {
  uint8_t b[15];
  const twi::Status s = read_regs_retry(kMpuAddr, reg::INT_STATUS, b, sizeof b);
  if (s != twi::Status::ok) return s;
  *int_status = b[0];
  for (uint8_t i = 0; i < 7; ++i) out->v[i] = be16(&b[1 + 2 * i]);
  return s;
}

void data_ready_attach() {
  pinMode(kPinMpuInt, INPUT);
  g_drdy = false;
  attachInterrupt(digitalPinToInterrupt(kPinMpuInt), on_data_ready, RISING);
}
void data_ready_detach() { detachInterrupt(digitalPinToInterrupt(kPinMpuInt)); }
void data_ready_clear() {
  g_drdy = false;
  uint8_t is;
  read_int_status(&is);  // a latch left high (nobody read INT_STATUS) gives no new edge
}
uint32_t data_ready_edges() {
  noInterrupts();
  const uint32_t e = g_edges;
  interrupts();
  return e;
}

bool data_ready_wait(uint16_t timeout_ms) {
  const uint32_t t0 = millis();
  while (true) {
    if (power::sleep_until_set(&g_drdy)) {
      g_drdy = false;
      return true;
    }
    const uint32_t dt = millis() - t0;
    // A latch left high by a failed INT_STATUS read gives no new edge: accept the level.
    if (dt > timeout_ms / 2 && digitalRead(kPinMpuInt) == HIGH) return true;
    if (dt > timeout_ms) return false;
  }
}

// ------------------------------------------------------------------ AK8963

twi::Status mag_init() {
  mag_state.present = false;
  twi::Status s;
  if ((s = write_reg(reg::USER_CTRL, 0x00)) != twi::Status::ok) return s;
  if ((s = write_reg(reg::INT_PIN_CFG, kIntPinCfg)) != twi::Status::ok) return s;
  uint8_t wia = 0;
  if ((s = read_regs_retry(kMagAddr, magreg::WIA, &wia, 1)) != twi::Status::ok) return s;
  mag_state.wia = wia;
  if (wia != kMagWia) return twi::Status::nack_data;  // something else answers at 0x0C
  // Datasheet 8.3.11 / 9.3: ASA is readable only in fuse-ROM mode; power down between modes.
  if ((s = write_retry(kMagAddr, magreg::CNTL1, kMagModePowerDown)) != twi::Status::ok) return s;
  power::delay_ms(1);
  if ((s = write_retry(kMagAddr, magreg::CNTL1, kMagModeFuseRom)) != twi::Status::ok) return s;
  power::delay_ms(1);
  if ((s = read_regs_retry(kMagAddr, magreg::ASAX, mag_state.asa, 3)) != twi::Status::ok) return s;
  if ((s = write_retry(kMagAddr, magreg::CNTL1, kMagModePowerDown)) != twi::Status::ok) return s;
  power::delay_ms(1);
  if ((s = write_retry(kMagAddr, magreg::CNTL1, kMagModeCont2_16bit)) != twi::Status::ok) return s;
  mag_state.present = true;
  return s;
}

twi::Status mag_read(int16_t h[3], uint8_t* st1, uint8_t* st2) {
  uint8_t b[8];  // ST1 HXL HXH HYL HYH HZL HZH ST2
  const twi::Status s = read_regs_retry(kMagAddr, magreg::ST1, b, sizeof b);
  if (s != twi::Status::ok) return s;
  *st1 = b[0];
  *st2 = b[7];
  h[0] = le16(&b[1]);
  h[1] = le16(&b[3]);
  h[2] = le16(&b[5]);
  return s;
}

// ------------------------------------------------------------------ self-tests

void imu_self_test(ImuSelfTest* r) {
  r->pass = false;
  twi::Status s = twi::Status::ok;
  // AN-MPU-9250A-03 section 3.0 / thesis 2.1.4 steps 1-3: 1 kHz, DLPF 2 (92 Hz), 2 g, 250 dps.
  const ImuConfig st_cfg = {2, 0, 0, 0};
  if ((s = configure(st_cfg)) != twi::Status::ok) {
    r->bus = s;
    return;
  }
  power::delay_ms(250);
  if (!mean6(200, r->off, &s)) {
    r->bus = s;
    return;
  }
  // Step 5: self-test on for all axes.
  if ((s = write_reg(reg::ACCEL_CONFIG, 0xE0)) != twi::Status::ok ||
      (s = write_reg(reg::GYRO_CONFIG, 0xE0)) != twi::Status::ok) {
    r->bus = s;
    return;
  }
  power::delay_ms(25);
  const bool ok_on = mean6(200, r->on, &s);
  // Self-test off again before anything else (AN 3.1).
  write_reg(reg::ACCEL_CONFIG, 0x00);
  write_reg(reg::GYRO_CONFIG, 0x00);
  power::delay_ms(25);
  if (!ok_on) {
    r->bus = s;
    return;
  }
  uint8_t a[3], g[3];
  if ((s = read_regs_retry(kMpuAddr, reg::SELF_TEST_X_ACCEL, a, 3)) != twi::Status::ok ||
      (s = read_regs_retry(kMpuAddr, reg::SELF_TEST_X_GYRO, g, 3)) != twi::Status::ok) {
    r->bus = s;
    return;
  }
  r->bus = twi::Status::ok;
  for (uint8_t i = 0; i < 3; ++i) {
    r->code[i] = a[i];
    r->code[3 + i] = g[i];
  }
  bool pass = true;
  for (uint8_t i = 0; i < 6; ++i) {
    const int32_t resp = int32_t(r->on[i]) - int32_t(r->off[i]);
    const bool is_gyro = i >= 3;
    if (r->code[i] != 0) {
      // thesis 2.8 with FS = 0: ST_OTP = 2620 * 1.01^(code - 1)
      const float otp = 2620.0f * powf(1.01f, float(r->code[i]) - 1.0f);
      const float ratio = float(resp) / otp;
      r->ratio_pct[i] = int16_t(lroundf(ratio * 100.0f));
      if (is_gyro ? !(ratio > 0.5f) : !(ratio > 0.5f && ratio < 1.5f)) pass = false;
    } else {
      // AN-MPU-9250A-03 3.2 criterion B (factory code 0): absolute limits.
      r->ratio_pct[i] = 0;
      const int32_t ar = resp < 0 ? -resp : resp;
      if (is_gyro ? ar < 60L * 131L : (ar < 3686L || ar > 11059L)) pass = false;  // 60 dps; 225-675 mg
    }
  }
  // AN 3.2 criterion C, gyro part: |OS| <= 20 dps at 250 dps. (The accel offset limit needs the
  // gravity direction; bbx-calib judges it from the stored means.)
  for (uint8_t i = 3; i < 6; ++i) {
    const int32_t os = r->off[i];
    if (os > 20L * 131L || os < -20L * 131L) pass = false;
  }
  r->pass = pass;
}

void mag_self_test(MagSelfTest* r) {
  r->pass = false;
  r->data_ready = false;
  for (uint8_t i = 0; i < 3; ++i) r->raw[i] = r->adj[i] = 0;
  twi::Status s;
  if (!mag_state.present && (s = mag_init()) != twi::Status::ok) {
    r->bus = s;
    return;
  }
  // AK8963 datasheet 9.4.4 / thesis 2.1.4: power-down, ASTC.SELF=1, self-test mode, wait DRDY,
  // read, ASTC.SELF=0, power-down.
  if ((s = write_retry(kMagAddr, magreg::CNTL1, kMagModePowerDown)) != twi::Status::ok) {
    r->bus = s;
    return;
  }
  power::delay_ms(10);
  {
    // A continuous-mode result left unread keeps ST1.DRDY set: read it out (ST1..ST2) so the
    // DRDY waited for below belongs to the self-test measurement.
    uint8_t a, b;
    int16_t v[3];
    mag_read(v, &a, &b);
  }
  // ASTC: only bit 6 (SELF) may be written as 1 (the thesis wrote 0x64, which also sets
  // reserved bits; the datasheet says 0x40).
  write_retry(kMagAddr, magreg::ASTC, 0x40);
  s = write_retry(kMagAddr, magreg::CNTL1, kMagModeSelfTest_16bit);
  uint8_t st1 = 0, st2 = 0;
  int16_t h[3] = {0, 0, 0};
  if (s == twi::Status::ok) {
    const uint32_t t0 = millis();
    while (millis() - t0 < 100) {  // the measurement takes about 8 ms
      uint8_t v = 0;
      if (twi::read_regs(kMagAddr, magreg::ST1, &v, 1) == twi::Status::ok && (v & kMagSt1Drdy)) {
        r->data_ready = true;
        break;
      }
      power::delay_ms(2);
    }
    if (r->data_ready) s = mag_read(h, &st1, &st2);
  }
  write_retry(kMagAddr, magreg::ASTC, 0x00);
  write_retry(kMagAddr, magreg::CNTL1, kMagModePowerDown);
  power::delay_ms(1);
  write_retry(kMagAddr, magreg::CNTL1, kMagModeCont2_16bit);  // back to operation mode
  r->bus = s;
  if (s != twi::Status::ok || !r->data_ready) return;
  for (uint8_t i = 0; i < 3; ++i) {
    r->raw[i] = h[i];
    // thesis 2.9: H_adj = H * ((ASA - 128) * 0.5 / 128 + 1), in integer arithmetic
    const int32_t num = int32_t(h[i]) * (int32_t(mag_state.asa[i]) + 128);
    r->adj[i] = int16_t(num / 256);
  }
  // Datasheet table 9.4.4 (16-bit): -200 <= HX, HY <= 200; -3200 <= HZ <= -800 (thesis Table 2.2).
  r->pass = (r->adj[0] >= -200 && r->adj[0] <= 200) && (r->adj[1] >= -200 && r->adj[1] <= 200) &&
            (r->adj[2] >= -3200 && r->adj[2] <= -800) && !(st2 & kMagSt2Hofl);
}

}  // namespace mpu
