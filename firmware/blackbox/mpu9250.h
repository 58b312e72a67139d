// MPU-9250 (accel, gyro, temperature) and AK8963 (magnetometer, bypass mode) driver.
// Every bus access is bounded (twi_bus) and retried; failures are returned, never waited out.
#pragma once
#include <stdint.h>

#include "twi_bus.h"

namespace mpu {

struct ImuConfig {
  uint8_t dlpf;        // CONFIG.DLPF_CFG and ACCEL_CONFIG_2.A_DLPF_CFG (same code for both)
  uint8_t accel_fs;    // ACCEL_FS_SEL 0..3
  uint8_t gyro_fs;     // GYRO_FS_SEL 0..3
  uint8_t smplrt_div;  // SMPLRT_DIV (rate = 1 kHz / (1 + div) with DLPF 1..6)
};

// Raw sample in chip order: ax ay az temp gx gy gz.
struct Raw {
  int16_t v[7];
};

// Reads WHO_AM_I; true when it answers 0x71 or 0x73.
bool who_am_i(uint8_t* who, twi::Status* st);
// Wakes the chip (PLL clock), waits 200 ms, applies cfg, routes data-ready to INT (latched,
// bypass on). Returns the first failing bus status, or ok.
twi::Status configure(const ImuConfig& cfg);
twi::Status write_reg(uint8_t reg, uint8_t value);  // 3 attempts
twi::Status read_sample(Raw* out, uint8_t* int_status);  // INT_STATUS..GYRO_ZOUT in one burst
twi::Status read_int_status(uint8_t* s);

// ---- Data-ready line (MPU INT -> D2 / INT4, rising edge).
void data_ready_attach();
void data_ready_detach();
void data_ready_clear();  // forget a pending edge and release the INT latch (reads INT_STATUS)
// Sleeps until a data-ready edge (or INT seen stuck high for a full timeout/2); false on timeout.
bool data_ready_wait(uint16_t timeout_ms);
uint32_t data_ready_edges();

// ---- AK8963.
struct MagState {
  bool present;
  uint8_t wia;
  uint8_t asa[3];
};
extern MagState mag_state;
// Bypass on, I2C master off, WIA check, ASA from fuse ROM, continuous mode 2, 16-bit.
twi::Status mag_init();
// One read of ST1..ST2. Returns st1 in *st1 and st2 in *st2 (ST2 read ends the data protection).
twi::Status mag_read(int16_t h[3], uint8_t* st1, uint8_t* st2);

// ---- Self-tests (AN-MPU-9250A-03 / thesis 2.1.4, B.6, B.7). Leave the IMU unconfigured:
// the caller re-applies its configuration afterwards.
struct ImuSelfTest {
  int16_t off[6];      // mean of 200 samples, self-test off: ax ay az gx gy gz (2 g, 250 dps)
  int16_t on[6];       // mean of 200 samples, self-test on
  uint8_t code[6];     // factory ST codes: SELF_TEST_X/Y/Z_ACCEL, SELF_TEST_X/Y/Z_GYRO
  int16_t ratio_pct[6];  // 100 * response / ST_OTP (thesis 2.8); 0 if the code is 0
  bool pass;
  twi::Status bus;
};
void imu_self_test(ImuSelfTest* r);

struct MagSelfTest {
  int16_t raw[3];  // as read, 16-bit
  int16_t adj[3];  // ASA-adjusted (thesis 2.9)
  bool pass;       // datasheet / thesis Table 2.2 limits for 16-bit output
  bool data_ready;
  twi::Status bus;
};
void mag_self_test(MagSelfTest* r);

}  // namespace mpu
