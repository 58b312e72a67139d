// Binary records with the source's layouts (thesis Appendix B.1, Defs.h):
//  - FactoryRecord: internal EEPROM from address 0 (CF_* offsets, lines 120-227);
//  - OpRecord: SRAM configuration area from 0x37E60 (OP_* / OPC_* offsets, lines 53-109),
//    followed by bbx extensions in the source's "OP_VAZIO" (free) space.
// AVR is little-endian and packs structs byte by byte; static_asserts pin every Defs.h offset.
#pragma once
#include <stddef.h>
#include <stdint.h>

struct FactoryRecord {
  uint16_t ok;              // CF_OK 0x00: SS = calibration complete
  char date[14];            // CF_DATA 0x02 "dd/mm/yy"
  char place[32];           // CF_LOCAL 0x10
  char g_standard[16];      // CFG_PADRAO 0x30 "9.80665"
  char g_local[16];         // CFG_LOCAL 0x40 "9.7808439"
  int16_t g_standard_milli; // CFG_PADRAO_BIN 0x50 (bbx: mm/s^2)
  int16_t g_local_milli;    // CFG_LOCAL_BIN 0x52
  uint16_t who_am_i;        // CF_WHO 0x54
  uint16_t rate_hz;         // CF_FA 0x56
  uint16_t dlpf;            // CF_BW 0x58 (DLPF code)
  uint16_t count;           // CF_QTD 0x5A
  uint16_t accel_fs;        // CF_ESC_AC 0x5C (ACCEL_FS_SEL code)
  uint16_t gyro_fs;         // CF_ESC_GI 0x5E (GYRO_FS_SEL code)
  int16_t mean[7];          // CF_AX..CF_GZ 0x60: ax ay az tp gx gy gz
  int32_t sum[7];           // CF_AX_SOMA.. 0x6E
  int16_t first[7];         // CF_AX_PRI.. 0x8A
  int16_t last[7];          // CF_AX_ULT.. 0x98
  uint16_t st_ok;           // CF_ST_OK 0xA4 (SS/NN)
  int16_t st_off[6];        // CF_ST_OFF_AX.. ax ay az gx gy gz
  int16_t st_on[6];         // CF_ST_ON_AX..
  int16_t st_reg[6];        // CF_ST_REG_AX.. factory self-test codes
  int16_t st_tol[6];        // CF_ST_TOL_AX.. bbx: 100 * response / ST_OTP
  uint16_t mag_ok;          // CF_MAG_OK (SS: min/max calibration done)
  uint16_t sth_ok;          // CF_STH_OK (SS: magnetometer self-test passed)
  int16_t sth[3];           // CF_STH_HX.. (ASA-adjusted)
  int16_t asa[3];           // CF_HX_ASA..
  int16_t h_off_x10[3];     // CF_HX_OFF.. (max+min)/2 * 10
  int16_t h_scale_x10[3];   // CF_HX_ESC.. mean half-range / half-range * 10
  int16_t six_point[6];     // CF_AX_X_CIMA, _BAIXO, CF_AX_Y_CIMA, _BAIXO, CF_AX_Z_CIMA, _BAIXO
  int16_t h_minmax[6];      // CF_HX_MIN, MAX, HY_MIN, MAX, HZ_MIN, MAX
};
static_assert(offsetof(FactoryRecord, place) == 0x10, "CF_LOCAL");
static_assert(offsetof(FactoryRecord, who_am_i) == 0x54, "CF_WHO");
static_assert(offsetof(FactoryRecord, mean) == 0x60, "CF_AX");
static_assert(offsetof(FactoryRecord, sum) == 0x6E, "CF_AX_SOMA");
static_assert(offsetof(FactoryRecord, first) == 0x8A, "CF_AX_PRI (Defs.h comment says 88; arithmetic gives 8A)");
static_assert(offsetof(FactoryRecord, st_ok) == 0xA6, "CF_ST_OK");
static_assert(sizeof(FactoryRecord) == 0x10C, "factory record size");

// Trigger source bits (bbx extension, mirrors OP_DISP_*).
enum TriggerAxis : uint8_t { kTrigAx = 1, kTrigAy = 2, kTrigAz = 4, kTrigGx = 8, kTrigGy = 16, kTrigGz = 32 };

struct OpRecord {
  uint16_t ok;             // OP_OK: power-on calibration done
  uint16_t crashed;        // OP_BATEU
  uint16_t st_ok;          // OP_ST_OK: IMU self-test passed (copied from the factory record)
  uint16_t sth_ok;         // OP_STH_OK
  uint16_t cf_ok;          // OP_CF_OK: factory calibration present
  uint16_t cfh_ok;         // OP_CFH_OK: magnetometer factory calibration present
  // power-on calibration (OPC_*)
  uint16_t pc_rate_div;    // OPC_FREQ_AG (SMPLRT_DIV code)
  uint16_t pc_dlpf;        // OPC_BW_AG
  uint16_t pc_accel_fs;    // OPC_ESC_AC
  uint16_t pc_gyro_fs;     // OPC_ESC_GI
  uint16_t pc_count_ag;    // OPC_QTD_AG
  int16_t pc_mean[7];      // OPC_AX OPC_AY OPC_AZ OPC_TP OPC_GX OPC_GY OPC_GZ
  uint16_t pc_count_mag;   // OPC_QTD_MG
  uint16_t pc_mag_cntl1;   // OPC_ESC_MG: AK8963 CNTL1 used (0x16)
  int16_t pc_h[3];         // OPC_HX OPC_HY OPC_HZ (raw, no ASA)
  // operation (OP_*)
  uint16_t op_rate_div;    // OP_FREQ_AG
  uint16_t op_dlpf;        // OP_BW_AG
  uint16_t op_accel_fs;    // OP_ESC_AC
  uint16_t op_gyro_fs;     // OP_ESC_GI
  uint16_t op_mag_cntl1;   // OP_ESC_MG: AK8963 CNTL1 (0x16)
  int16_t lim[6];          // OP_LIM_AX..GZ: |value| thresholds, g (accel) and dps (gyro)
  // trigger record
  uint32_t trig_mpu_addr;  // OP_MPU_ADR
  uint32_t trig_gps_addr;  // OP_GPS_ADR
  int16_t trig_temp_raw;   // OP_DISP_TP
  uint16_t trig_axis[6];   // OP_DISP_AX..GZ (SS/NN)
  uint16_t user_break;     // OP_BRK
  uint32_t last_mpu_addr;  // OP_ULT_ADR
  char crash_date[8];      // OP_AC_DATA "ddmmyy"
  char crash_time[12];     // OP_AC_HORA "hhmmss.sss"
  // ---- bbx extensions (OP_VAZIO, offset 0x74 on)
  uint16_t ext_version;      // layout version of this extension block (1)
  uint8_t who_am_i;
  uint8_t mag_wia;
  uint8_t asa[3];
  uint8_t mag_present;
  uint32_t samples_written;  // records written since 'S' (may exceed 12,720: ring wrapped)
  uint32_t first_mpu_addr;   // oldest record in the ring
  uint32_t trig_index;       // sample number (from 0) of the trigger record
  uint16_t post_trigger;     // post-trigger window, samples
  uint16_t gps_records;      // GPS records written (ring of 256)
  uint32_t gps_next_addr;    // where the next GPS record would go
  uint16_t gps_bad;          // NMEA sentences rejected (checksum, length, framing)
  uint16_t mag_not_ready;    // samples whose magnetometer value was not fresh (ST1.DRDY = 0)
  uint16_t mag_overflow;     // samples with ST2.HOFL
  uint16_t imu_read_errors;  // failed sample reads (record holds the previous values)
  uint16_t drdy_timeouts;    // data-ready waits that timed out
  uint16_t i2c_failures;     // all failed I2C transfers since boot
  uint8_t stop_reason;       // 0 none, 1 trigger+window, 2 user, 3 memory full, 4 IMU lost
  uint8_t trig_axes;         // TriggerAxis bits
  uint8_t ee_copy;           // 0 not done, 1 done+verified, 2 failed, 3 skipped (not crashed)
  uint8_t reset_cause;       // MCUSR at boot
  uint16_t max_sample_us;    // longest data-ready -> record stored time (sleeping included)
  uint16_t mean_sample_us;   // mean of the same
  // ---- extension version 2 (firmware 2.x, dump format 2)
  uint32_t serial;           // device serial (events.h; 0xFFFFFFFF not programmed)
  uint32_t event_number;     // number of this acquisition's event (0: no event)
  uint32_t event_counter;    // events since manufacture, after this one
  uint8_t trig_source;       // events::TriggerSource
  uint8_t lock_reason;       // events::LockReason
  uint8_t event_slot;        // slot in the event table (0xFF: not stored, table full)
  uint8_t imu_st;            // self-test state: 0 not run, 1 passed, 2 failed
  uint8_t mag_st;
  uint8_t copy_kept;         // 1: the 24AA1025 copy was not made: it holds a locked event
  int16_t trig_tilt_deg;     // tilt from the power-on attitude at the trigger
  int16_t trig_rate_dps;     // horizontal rate at the trigger
  int16_t peak_tilt_deg;     // largest tilt in the acquisition
  uint16_t delta_v_x10;      // max |delta-V| over 150 ms from the trigger on, km/h x10
  uint16_t clipped;          // samples with an accel axis at >= 98 % of full scale
  uint16_t gps_ok;           // NMEA sentences accepted
  uint16_t gps_incomplete;   // GPS records missing one of RMC/VTG/GGA/GSA
  uint16_t gps_orphans;      // untimed sentences dropped (no epoch to tie them to)
  uint16_t gps_pps;          // PPS edges seen while recording
  uint8_t rollover_on;       // rollover trigger enabled (R1)
};
static_assert(offsetof(OpRecord, pc_rate_div) == 12, "OPC_FREQ_AG");
static_assert(offsetof(OpRecord, op_rate_div) == 46, "OP_FREQ_AG");
static_assert(offsetof(OpRecord, trig_mpu_addr) == 68, "OP_MPU_ADR");
static_assert(offsetof(OpRecord, last_mpu_addr) == 92, "OP_ULT_ADR");
static_assert(offsetof(OpRecord, crash_time) == 104, "OP_AC_HORA");
static_assert(offsetof(OpRecord, ext_version) == 116, "OP_VAZIO");
static_assert(sizeof(OpRecord) <= 416, "configuration area is 416 bytes");
constexpr uint16_t kOpExtVersion = 2;
