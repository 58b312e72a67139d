// Constants of the bbx black box (thesis Appendix B.1 "Defs.h", translated and extended).
// Register numbers: MPU-9250 Register Map rev 1.6 and AK8963 datasheet section 8.
// Pins and buses: the lead's HARDWARE.md contract (repeated in firmware/README.md).
#pragma once
#include <stdint.h>

#define BBX_FW_VERSION "2.1.0"
#define BBX_DUMP_FORMAT 2

// ---- Yes/no codes of the source (Defs.h COD_SIM / COD_NAO): two ASCII 'S' or 'N'.
constexpr uint16_t kCodeYes = 0x5353;  // "SS"
constexpr uint16_t kCodeNo = 0x4E4E;   // "NN"

// ---- Logical SPI SRAM map (thesis Table 3.1). Two 23LC1024 form one 256 kB space.
constexpr uint32_t kMpuAreaStart = 0x00000UL;
constexpr uint32_t kMpuAreaEnd = 0x37E60UL;   // exclusive
constexpr uint32_t kCfgAreaStart = 0x37E60UL;  // operation/power-on/trigger record (OP_*)
constexpr uint32_t kCfgAreaEnd = 0x38000UL;
constexpr uint32_t kGpsAreaStart = 0x38000UL;
constexpr uint32_t kGpsAreaEnd = 0x40000UL;
constexpr uint8_t kMpuRecordBytes = 18;        // MPU_PASSO: ax ay az gx gy gz hx hy hz (int16 LE)
constexpr uint16_t kMpuRecords = 12720;        // (kMpuAreaEnd - kMpuAreaStart) / 18
constexpr uint8_t kGpsRecordBytes = 128;       // GPS_PASSO / GPS_DADOS_TAM
constexpr uint16_t kGpsRecords = 256;
constexpr uint32_t kSramChipBytes = 0x20000UL;
static_assert(kMpuAreaStart + uint32_t(kMpuRecords) * kMpuRecordBytes == kMpuAreaEnd, "MPU area");
static_assert(kGpsAreaStart + uint32_t(kGpsRecords) * kGpsRecordBytes == kGpsAreaEnd, "GPS area");

// ---- Operation defaults (Defs.h OP_*, LIMIAR_*).
constexpr uint8_t kSampleRateDiv100Hz = 9;  // SMPLRT_DIV: 1 kHz / (1 + 9) = 100 Hz
// ACCEL_FS_SEL 3 = +-16 g: a departure from the seed's +-8 g (Defs.h OP_ESC_ACEL), because a
// 50 km/h barrier crash peaks near 24 g; +-16 g is the MPU-9250's widest range (README).
constexpr uint8_t kOpAccelFs = 3;
constexpr int16_t kOpAccelLsbPerG = 16384 >> kOpAccelFs;  // 2048
constexpr uint8_t kOpGyroFs = 3;            // GYRO_FS_SEL 3 = +-2000 dps
// DLPF_CFG 3 (gyro 41 Hz / 5.9 ms; accel A_DLPF_CFG 3 = 44.8 Hz / 4.88 ms, register map p.13-15):
// below the 50 Hz Nyquist limit of 100 Hz sampling (anti-aliasing) while a 50-150 ms crash pulse
// keeps its shape; the thesis's 5 Hz (code 6) would smear such a pulse over ~33 ms of delay.
constexpr uint8_t kOpDlpf = 3;
constexpr uint8_t kOpPoweronSamplesAg = 8;   // OP_QTD_MED_AG
constexpr uint8_t kOpPoweronSamplesMag = 64; // OP_QTD_MED_MG
constexpr int16_t kDefaultTriggerAccelG = 4;     // LIMIAR_AX/AY/AZ
constexpr int16_t kDefaultTriggerGyroDps = 1000; // LIMIAR_GX/GY/GZ
constexpr uint16_t kDefaultPostTriggerSamples = 500;  // 5.00 s at 100 Hz (bbx choice)

// ---- Factory calibration (Defs.h CF_*).
#define CF_DEFAULT_DATE "24/07/20"   // CF_HOJE, used only when no valid GPS date was received
#define CF_DEFAULT_PLACE "Brasilia"  // CF_BSB
#define CF_G_STANDARD "9.80665"      // G_PADRAO
#define CF_G_LOCAL "9.7808439"       // G_BSB
constexpr int16_t kGStandardMilli = 9807;   // bbx choice: integer copies in mm/s^2 (rounded)
constexpr int16_t kGLocalMilli = 9781;
constexpr uint8_t kCfWaitS = 10;          // CF_ESPERA
constexpr uint16_t kCfRateHz = 100;       // CF_FREQ
constexpr uint16_t kCfSamples = 256;      // CF_QTD_MED
constexpr uint8_t kSixPointDiscard = 160; // thesis 3.4.2 item 6
constexpr uint8_t kSixPointMean = 30;

// ---- Table 3.2 configuration (calibration state).
constexpr uint8_t kCalAccelFs = 0;  // +-2 g
constexpr uint8_t kCalGyroFs = 0;   // +-250 dps
constexpr uint8_t kCalDlpf = 6;     // gyro 5 Hz / 33.48 ms, accel 5.05 Hz / 32.48 ms

// ---- MPU-9250 (I2C 0x68).
constexpr uint8_t kMpuAddr = 0x68;
constexpr uint8_t kMpuWhoAmI6500 = 0x71;  // genuine MPU-9250
constexpr uint8_t kMpuWhoAmIAlt = 0x73;   // value the thesis's board answered (MPU9250_WHO)
namespace reg {
constexpr uint8_t SELF_TEST_X_GYRO = 0x00, SELF_TEST_Y_GYRO = 0x01, SELF_TEST_Z_GYRO = 0x02;
constexpr uint8_t SELF_TEST_X_ACCEL = 0x0D, SELF_TEST_Y_ACCEL = 0x0E, SELF_TEST_Z_ACCEL = 0x0F;
constexpr uint8_t SMPLRT_DIV = 0x19, CONFIG = 0x1A, GYRO_CONFIG = 0x1B, ACCEL_CONFIG = 0x1C;
constexpr uint8_t ACCEL_CONFIG_2 = 0x1D, FIFO_EN = 0x23, INT_PIN_CFG = 0x37, INT_ENABLE = 0x38;
constexpr uint8_t INT_STATUS = 0x3A, ACCEL_XOUT_H = 0x3B, TEMP_OUT_H = 0x41;
constexpr uint8_t USER_CTRL = 0x6A, PWR_MGMT_1 = 0x6B, PWR_MGMT_2 = 0x6C, WHO_AM_I = 0x75;
}  // namespace reg
constexpr uint8_t kIntPinCfg = 0x22;  // LATCH_INT_EN | BYPASS_EN (HARDWARE.md)
constexpr uint8_t kIntEnable = 0x01;  // RAW_RDY_EN

// ---- AK8963 (I2C 0x0C in bypass mode).
constexpr uint8_t kMagAddr = 0x0C;
constexpr uint8_t kMagWia = 0x48;
namespace magreg {
constexpr uint8_t WIA = 0x00, ST1 = 0x02, HXL = 0x03, ST2 = 0x09, CNTL1 = 0x0A, CNTL2 = 0x0B;
constexpr uint8_t ASTC = 0x0C, ASAX = 0x10;
}  // namespace magreg
constexpr uint8_t kMagModePowerDown = 0x00;
constexpr uint8_t kMagModeFuseRom = 0x0F;
constexpr uint8_t kMagModeCont2_16bit = 0x16;     // BIT=1 (16-bit), MODE=0110 (100 Hz)
constexpr uint8_t kMagModeSelfTest_16bit = 0x18;  // BIT=1, MODE=1000
constexpr uint8_t kMagSt1Drdy = 0x01, kMagSt1Dor = 0x02, kMagSt2Hofl = 0x08, kMagSt2Bitm = 0x10;

// ---- 24AA1025 EEPROMs: 7-bit address 1010 B A1 A0 (B = 64 kB block select).
constexpr uint8_t kEepromBase = 0x50;
constexpr uint8_t kEepromPage = 128;

// ---- Pins (HARDWARE.md).
constexpr uint8_t kPinMpuInt = 2;  // PE4 / INT4, rising edge
constexpr uint8_t kPinSramCs0 = 49, kPinSramCs1 = 48, kPinSpiSs = 53;
constexpr uint8_t kPinKeypad = 0;  // A0

// ---- GPS record layout (Defs.h lines 321-340: offsets inside gps_dados[128]).
namespace gpsoff {
constexpr uint8_t STATUS = 0, TIME = 2, DATE = 13, LAT = 20, NS = 31, LON = 33, EW = 45;
constexpr uint8_t SPEED_KN = 47, COURSE = 55, PDOP = 63, HDOP = 69, VDOP = 75, SPEED_KMH = 81;
constexpr uint8_t SPEED_UNIT = 88, FIX = 90, SATS = 92, ALT = 95, ALT_UNIT = 102, MPU_ADDR = 104;
// bbx v2, in gps_dados' free bytes: sentence mask (gps::kRmc..kPps), then 24-bit little-endian
// sample numbers of each sentence's '$' (RMC, VTG, GGA, GSA), the sample before the PPS edge and
// the microseconds from that sample's data-ready edge to the PPS edge (uint16).
constexpr uint8_t MASK = 109, AT_RMC = 110, AT_VTG = 113, AT_GGA = 116, AT_GSA = 119;
constexpr uint8_t PPS_SAMPLE = 122, PPS_US = 125;
constexpr uint8_t END = 127;  // first unused byte
static_assert(END <= 128, "gps_dados is 128 bytes");
}  // namespace gpsoff
constexpr uint8_t kPinGpsPps = 3;  // D3 = PE5 = INT5, rising edge (bbx v2; not in the thesis)
