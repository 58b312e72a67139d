#pragma once
// The dump grammar as data: one table per section (docs/dump-format.md, sections 5-7). The parser,
// the writer and the doc agree with these tables; tests/parse/grammar_doc_test.cpp checks the doc's
// tables against them row by row. Defs.h names refer to thesis Appendix B.1.
#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace bbx::parse {

/// Value types of docs/dump-format.md section 4.
enum class FieldType { i16, u8, u16, i32, u32, addr, code, text, token };

struct FieldSpec {
  std::string_view name;     ///< English snake_case name printed in the dump
  FieldType type;
  std::size_t max_len;       ///< text/token: maximum characters (Defs.h size minus NUL); else 0
  std::string_view unit;     ///< "-" none, "raw" counts, or a unit
  std::string_view defs_h;   ///< Defs.h field it stores ("-" when none)
  std::string_view meaning;
};

/// Sections of a dump (thesis Table 3.3 letters).
enum class SectionId { f, l, m, g };
inline constexpr std::array<SectionId, 4> all_sections{SectionId::f, SectionId::l, SectionId::m,
                                                       SectionId::g};
[[nodiscard]] constexpr char section_letter(SectionId s) {
  switch (s) {
    case SectionId::f: return 'f';
    case SectionId::l: return 'l';
    case SectionId::m: return 'm';
    case SectionId::g: return 'g';
  }
  return '?';
}
[[nodiscard]] constexpr std::optional<SectionId> section_from_letter(char c) {
  switch (c) {
    case 'f': return SectionId::f;
    case 'l': return SectionId::l;
    case 'm': return SectionId::m;
    case 'g': return SectionId::g;
    default: return std::nullopt;
  }
}

/// Format version this library reads and writes.
inline constexpr int dump_format_version = 1;
/// Longest record line accepted, bytes before the terminator.
inline constexpr std::size_t max_record_line_bytes = 200;
/// Defs.h COD_SIM / COD_NAO ("SS" / "NN").
inline constexpr int code_yes = 0x5353;
inline constexpr int code_no = 0x4E4E;

/// Type as written in the doc tables ("i16", "text:13").
[[nodiscard]] std::string type_name(const FieldSpec& spec);
/// Inclusive numeric range of a numeric type.
struct IntRange {
  long long min;
  long long max;
};
[[nodiscard]] constexpr std::optional<IntRange> int_range(FieldType type) {
  switch (type) {
    case FieldType::i16: return IntRange{-32768, 32767};
    case FieldType::u8: return IntRange{0, 255};
    case FieldType::u16: return IntRange{0, 65535};
    case FieldType::code: return IntRange{0, 65535};
    case FieldType::i32: return IntRange{-2147483648LL, 2147483647LL};
    case FieldType::u32: return IntRange{0, 4294967295LL};
    case FieldType::addr: return IntRange{-1, 2147483647LL};
    case FieldType::text:
    case FieldType::token: return std::nullopt;
  }
  return std::nullopt;
}

/// docs/dump-format.md table `grammar:f`.
inline constexpr std::array<FieldSpec, 92> factory_fields{{
    {"factory_calibrated", FieldType::code, 0, "-", "CF_OK", "factory calibration was done (CF_COD_OK)"},
    {"date", FieldType::text, 13, "-", "CF_DATA", "calibration date as stored (CF_HOJE, \"24/07/20\")"},
    {"place", FieldType::text, 31, "-", "CF_LOCAL", "calibration place as stored (CF_BSB, \"Brasilia\")"},
    {"gravity_standard_text", FieldType::text, 15, "m/s^2", "CFG_PADRAO", "standard gravity as stored text (G_PADRAO 9.80665)"},
    {"gravity_local_text", FieldType::text, 15, "m/s^2", "CFG_LOCAL", "local gravity as stored text (G_BSB 9.7808439)"},
    {"gravity_standard_bin", FieldType::i16, 0, "raw", "CFG_PADRAO_BIN", "standard gravity as stored integer (scaling firmware-defined)"},
    {"gravity_local_bin", FieldType::i16, 0, "raw", "CFG_LOCAL_BIN", "local gravity as stored integer (scaling firmware-defined)"},
    {"who_am_i", FieldType::u8, 0, "-", "CF_WHO", "MPU WHO_AM_I answer (0x71 = 113 genuine MPU-9250)"},
    {"sample_rate_hz", FieldType::u16, 0, "Hz", "CF_FA", "sample rate used (CF_FREQ 100)"},
    {"dlpf_cfg", FieldType::u8, 0, "code", "CF_BW", "bandwidth used: CONFIG DLPF_CFG code"},
    {"sample_count", FieldType::u16, 0, "-", "CF_QTD", "samples averaged per axis (CF_QTD_MED 256)"},
    {"accel_fs_code", FieldType::u8, 0, "code", "CF_ESC_AC", "ACCEL_FS_SEL 0..3 (+-2/4/8/16 g)"},
    {"gyro_fs_code", FieldType::u8, 0, "code", "CF_ESC_GI", "GYRO_FS_SEL 0..3 (+-250/500/1000/2000 dps)"},
    {"mean_ax_raw", FieldType::i16, 0, "raw", "CF_AX", "mean accel x"},
    {"mean_ay_raw", FieldType::i16, 0, "raw", "CF_AY", "mean accel y"},
    {"mean_az_raw", FieldType::i16, 0, "raw", "CF_AZ", "mean accel z"},
    {"mean_temp_raw", FieldType::i16, 0, "raw", "CF_TP", "mean TEMP_OUT"},
    {"mean_gx_raw", FieldType::i16, 0, "raw", "CF_GX", "mean gyro x"},
    {"mean_gy_raw", FieldType::i16, 0, "raw", "CF_GY", "mean gyro y"},
    {"mean_gz_raw", FieldType::i16, 0, "raw", "CF_GZ", "mean gyro z"},
    {"sum_ax_raw", FieldType::i32, 0, "raw", "CF_AX_SOMA", "sum of accel x samples"},
    {"sum_ay_raw", FieldType::i32, 0, "raw", "CF_AY_SOMA", "sum of accel y samples"},
    {"sum_az_raw", FieldType::i32, 0, "raw", "CF_AZ_SOMA", "sum of accel z samples"},
    {"sum_temp_raw", FieldType::i32, 0, "raw", "CF_TP_SOMA", "sum of temperature samples"},
    {"sum_gx_raw", FieldType::i32, 0, "raw", "CF_GX_SOMA", "sum of gyro x samples"},
    {"sum_gy_raw", FieldType::i32, 0, "raw", "CF_GY_SOMA", "sum of gyro y samples"},
    {"sum_gz_raw", FieldType::i32, 0, "raw", "CF_GZ_SOMA", "sum of gyro z samples"},
    {"first_ax_raw", FieldType::i16, 0, "raw", "CF_AX_PRI", "first accel x sample"},
    {"first_ay_raw", FieldType::i16, 0, "raw", "CF_AY_PRI", "first accel y sample"},
    {"first_az_raw", FieldType::i16, 0, "raw", "CF_AZ_PRI", "first accel z sample"},
    {"first_temp_raw", FieldType::i16, 0, "raw", "CF_TP_PRI", "first temperature sample"},
    {"first_gx_raw", FieldType::i16, 0, "raw", "CF_GX_PRI", "first gyro x sample"},
    {"first_gy_raw", FieldType::i16, 0, "raw", "CF_GY_PRI", "first gyro y sample"},
    {"first_gz_raw", FieldType::i16, 0, "raw", "CF_GZ_PRI", "first gyro z sample"},
    {"last_ax_raw", FieldType::i16, 0, "raw", "CF_AX_ULT", "last accel x sample"},
    {"last_ay_raw", FieldType::i16, 0, "raw", "CF_AY_ULT", "last accel y sample"},
    {"last_az_raw", FieldType::i16, 0, "raw", "CF_AZ_ULT", "last accel z sample"},
    {"last_temp_raw", FieldType::i16, 0, "raw", "CF_TP_ULT", "last temperature sample"},
    {"last_gx_raw", FieldType::i16, 0, "raw", "CF_GX_ULT", "last gyro x sample"},
    {"last_gy_raw", FieldType::i16, 0, "raw", "CF_GY_ULT", "last gyro y sample"},
    {"last_gz_raw", FieldType::i16, 0, "raw", "CF_GZ_ULT", "last gyro z sample"},
    {"imu_self_test_passed", FieldType::code, 0, "-", "CF_ST_OK", "IMU self-test passed (thesis 2.1.4)"},
    {"st_off_ax_raw", FieldType::i16, 0, "raw", "CF_ST_OFF_AX", "self-test off mean, accel x (OS)"},
    {"st_off_ay_raw", FieldType::i16, 0, "raw", "CF_ST_OFF_AY", "self-test off mean, accel y"},
    {"st_off_az_raw", FieldType::i16, 0, "raw", "CF_ST_OFF_AZ", "self-test off mean, accel z"},
    {"st_off_gx_raw", FieldType::i16, 0, "raw", "CF_ST_OFF_GX", "self-test off mean, gyro x"},
    {"st_off_gy_raw", FieldType::i16, 0, "raw", "CF_ST_OFF_GY", "self-test off mean, gyro y"},
    {"st_off_gz_raw", FieldType::i16, 0, "raw", "CF_ST_OFF_GZ", "self-test off mean, gyro z"},
    {"st_on_ax_raw", FieldType::i16, 0, "raw", "CF_ST_ON_AX", "self-test on mean, accel x (ST_OS)"},
    {"st_on_ay_raw", FieldType::i16, 0, "raw", "CF_ST_ON_AY", "self-test on mean, accel y"},
    {"st_on_az_raw", FieldType::i16, 0, "raw", "CF_ST_ON_AZ", "self-test on mean, accel z"},
    {"st_on_gx_raw", FieldType::i16, 0, "raw", "CF_ST_ON_GX", "self-test on mean, gyro x"},
    {"st_on_gy_raw", FieldType::i16, 0, "raw", "CF_ST_ON_GY", "self-test on mean, gyro y"},
    {"st_on_gz_raw", FieldType::i16, 0, "raw", "CF_ST_ON_GZ", "self-test on mean, gyro z"},
    {"st_code_ax", FieldType::u8, 0, "code", "CF_ST_REG_AX", "SELF_TEST_X_ACCEL register (ST_CODE, thesis 2.8)"},
    {"st_code_ay", FieldType::u8, 0, "code", "CF_ST_REG_AY", "SELF_TEST_Y_ACCEL register"},
    {"st_code_az", FieldType::u8, 0, "code", "CF_ST_REG_AZ", "SELF_TEST_Z_ACCEL register"},
    {"st_code_gx", FieldType::u8, 0, "code", "CF_ST_REG_GX", "SELF_TEST_X_GYRO register"},
    {"st_code_gy", FieldType::u8, 0, "code", "CF_ST_REG_GY", "SELF_TEST_Y_GYRO register"},
    {"st_code_gz", FieldType::u8, 0, "code", "CF_ST_REG_GZ", "SELF_TEST_Z_GYRO register"},
    {"st_result_ax", FieldType::i16, 0, "%", "CF_ST_TOL_AX", "self-test result accel x as stored (percent, firmware-defined)"},
    {"st_result_ay", FieldType::i16, 0, "%", "CF_ST_TOL_AY", "self-test result accel y"},
    {"st_result_az", FieldType::i16, 0, "%", "CF_ST_TOL_AZ", "self-test result accel z"},
    {"st_result_gx", FieldType::i16, 0, "%", "CF_ST_TOL_GX", "self-test result gyro x"},
    {"st_result_gy", FieldType::i16, 0, "%", "CF_ST_TOL_GY", "self-test result gyro y"},
    {"st_result_gz", FieldType::i16, 0, "%", "CF_ST_TOL_GZ", "self-test result gyro z"},
    {"mag_calibrated", FieldType::code, 0, "-", "CF_MAG_OK", "magnetometer factory calibration done"},
    {"mag_self_test_passed", FieldType::code, 0, "-", "CF_STH_OK", "magnetometer self-test passed (Table 2.2)"},
    {"mag_st_hx_raw", FieldType::i16, 0, "raw", "CF_STH_HX", "self-test reading hx"},
    {"mag_st_hy_raw", FieldType::i16, 0, "raw", "CF_STH_HY", "self-test reading hy"},
    {"mag_st_hz_raw", FieldType::i16, 0, "raw", "CF_STH_HZ", "self-test reading hz"},
    {"asa_x", FieldType::u8, 0, "code", "CF_HX_ASA", "AK8963 fuse ROM ASAX (0x10)"},
    {"asa_y", FieldType::u8, 0, "code", "CF_HY_ASA", "AK8963 fuse ROM ASAY (0x11)"},
    {"asa_z", FieldType::u8, 0, "code", "CF_HZ_ASA", "AK8963 fuse ROM ASAZ (0x12)"},
    {"mag_offset_hx_x10", FieldType::i16, 0, "raw", "CF_HX_OFF", "hard-iron offset hx, counts x 10 (thesis 2.22)"},
    {"mag_offset_hy_x10", FieldType::i16, 0, "raw", "CF_HY_OFF", "hard-iron offset hy, counts x 10"},
    {"mag_offset_hz_x10", FieldType::i16, 0, "raw", "CF_HZ_OFF", "hard-iron offset hz, counts x 10"},
    {"mag_scale_hx_x10", FieldType::i16, 0, "raw", "CF_HX_ESC", "scale hx x 10 (thesis 2.24)"},
    {"mag_scale_hy_x10", FieldType::i16, 0, "raw", "CF_HY_ESC", "scale hy x 10"},
    {"mag_scale_hz_x10", FieldType::i16, 0, "raw", "CF_HZ_ESC", "scale hz x 10"},
    {"six_x_up_raw", FieldType::i16, 0, "raw", "CF_AX_X_CIMA", "ax with X axis up (six-point, thesis 2.12)"},
    {"six_x_down_raw", FieldType::i16, 0, "raw", "CF_AX_X_BAIXO", "ax with X axis down"},
    {"six_y_up_raw", FieldType::i16, 0, "raw", "CF_AX_Y_CIMA", "ay with Y axis up"},
    {"six_y_down_raw", FieldType::i16, 0, "raw", "CF_AX_Y_BAIXO", "ay with Y axis down"},
    {"six_z_up_raw", FieldType::i16, 0, "raw", "CF_AX_Z_CIMA", "az with Z axis up"},
    {"six_z_down_raw", FieldType::i16, 0, "raw", "CF_AX_Z_BAIXO", "az with Z axis down"},
    {"mag_min_hx_raw", FieldType::i16, 0, "raw", "CF_HX_MIN", "minimum hx while rotating (thesis 2.22)"},
    {"mag_max_hx_raw", FieldType::i16, 0, "raw", "CF_HX_MAX", "maximum hx"},
    {"mag_min_hy_raw", FieldType::i16, 0, "raw", "CF_HY_MIN", "minimum hy"},
    {"mag_max_hy_raw", FieldType::i16, 0, "raw", "CF_HY_MAX", "maximum hy"},
    {"mag_min_hz_raw", FieldType::i16, 0, "raw", "CF_HZ_MIN", "minimum hz"},
    {"mag_max_hz_raw", FieldType::i16, 0, "raw", "CF_HZ_MAX", "maximum hz"},
}};

/// docs/dump-format.md table `grammar:l`.
inline constexpr std::array<FieldSpec, 47> poweron_fields{{
    {"power_on_calibrated", FieldType::code, 0, "-", "OP_OK", "power-on calibration done"},
    {"crashed", FieldType::code, 0, "-", "OP_BATEU", "crash trigger fired"},
    {"imu_self_test_passed", FieldType::code, 0, "-", "OP_ST_OK", "IMU passed self-test"},
    {"mag_self_test_passed", FieldType::code, 0, "-", "OP_STH_OK", "magnetometer passed self-test"},
    {"factory_calibration_present", FieldType::code, 0, "-", "OP_CF_OK", "a factory calibration (CF) exists"},
    {"mag_factory_calibration_present", FieldType::code, 0, "-", "OP_CFH_OK", "magnetometer factory calibration exists"},
    {"cal_smplrt_div", FieldType::u8, 0, "code", "OPC_FREQ_AG", "power-on calibration SMPLRT_DIV (SAMPLE_RT_100Hz = 9)"},
    {"cal_dlpf_cfg", FieldType::u8, 0, "code", "OPC_BW_AG", "power-on calibration CONFIG DLPF_CFG"},
    {"cal_accel_fs_code", FieldType::u8, 0, "code", "OPC_ESC_AC", "power-on calibration ACCEL_FS_SEL"},
    {"cal_gyro_fs_code", FieldType::u8, 0, "code", "OPC_ESC_GI", "power-on calibration GYRO_FS_SEL"},
    {"cal_count_ag", FieldType::u16, 0, "-", "OPC_QTD_AG", "samples averaged, accel/gyro (OP_QTD_MED_AG 8)"},
    {"cal_mean_ax_raw", FieldType::i16, 0, "raw", "OPC_AX", "power-on mean accel x"},
    {"cal_mean_ay_raw", FieldType::i16, 0, "raw", "OPC_AY", "power-on mean accel y"},
    {"cal_mean_az_raw", FieldType::i16, 0, "raw", "OPC_AZ", "power-on mean accel z"},
    {"cal_mean_temp_raw", FieldType::i16, 0, "raw", "OPC_TP", "power-on mean TEMP_OUT"},
    {"cal_mean_gx_raw", FieldType::i16, 0, "raw", "OPC_GX", "power-on mean gyro x"},
    {"cal_mean_gy_raw", FieldType::i16, 0, "raw", "OPC_GY", "power-on mean gyro y"},
    {"cal_mean_gz_raw", FieldType::i16, 0, "raw", "OPC_GZ", "power-on mean gyro z"},
    {"cal_count_mag", FieldType::u16, 0, "-", "OPC_QTD_MG", "samples averaged, magnetometer (OP_QTD_MED_MG 64)"},
    {"cal_mag_cntl1", FieldType::u8, 0, "code", "OPC_ESC_MG", "AK8963 CNTL1 used (BIT<<4 | MODE, 0x16 = 16-bit continuous 2)"},
    {"cal_mean_hx_raw", FieldType::i16, 0, "raw", "OPC_HX", "power-on mean hx"},
    {"cal_mean_hy_raw", FieldType::i16, 0, "raw", "OPC_HY", "power-on mean hy"},
    {"cal_mean_hz_raw", FieldType::i16, 0, "raw", "OPC_HZ", "power-on mean hz"},
    {"op_smplrt_div", FieldType::u8, 0, "code", "OP_FREQ_AG", "operation SMPLRT_DIV (OP_FREQ)"},
    {"op_dlpf_cfg", FieldType::u8, 0, "code", "OP_BW_AG", "operation CONFIG DLPF_CFG"},
    {"op_accel_fs_code", FieldType::u8, 0, "code", "OP_ESC_AC", "operation ACCEL_FS_SEL (OP_ESC_ACEL = ACEL_FS_8G = 2)"},
    {"op_gyro_fs_code", FieldType::u8, 0, "code", "OP_ESC_GI", "operation GYRO_FS_SEL (OP_ESC_GIRO = GIRO_FS_2000 = 3)"},
    {"op_mag_cntl1", FieldType::u8, 0, "code", "OP_ESC_MG", "operation AK8963 CNTL1"},
    {"trigger_limit_ax_g", FieldType::u16, 0, "g", "OP_LIM_AX", "trigger threshold, absolute (LIMIAR_AX 4)"},
    {"trigger_limit_ay_g", FieldType::u16, 0, "g", "OP_LIM_AY", "trigger threshold (LIMIAR_AY 4)"},
    {"trigger_limit_az_g", FieldType::u16, 0, "g", "OP_LIM_AZ", "trigger threshold (LIMIAR_AZ 4)"},
    {"trigger_limit_gx_dps", FieldType::u16, 0, "dps", "OP_LIM_GX", "trigger threshold (LIMIAR_GX 1000)"},
    {"trigger_limit_gy_dps", FieldType::u16, 0, "dps", "OP_LIM_GY", "trigger threshold (LIMIAR_GY 1000)"},
    {"trigger_limit_gz_dps", FieldType::u16, 0, "dps", "OP_LIM_GZ", "trigger threshold (LIMIAR_GZ 1000)"},
    {"trigger_mpu_address", FieldType::addr, 0, "byte", "OP_MPU_ADR", "MPU SRAM address at trigger (-1 none)"},
    {"trigger_gps_address", FieldType::addr, 0, "byte", "OP_GPS_ADR", "GPS SRAM address at trigger (-1 none)"},
    {"trigger_temp_raw", FieldType::i16, 0, "raw", "OP_DISP_TP", "TEMP_OUT at trigger"},
    {"trigger_fired_ax", FieldType::code, 0, "-", "OP_DISP_AX", "ax exceeded its threshold"},
    {"trigger_fired_ay", FieldType::code, 0, "-", "OP_DISP_AY", "ay exceeded its threshold"},
    {"trigger_fired_az", FieldType::code, 0, "-", "OP_DISP_AZ", "az exceeded its threshold"},
    {"trigger_fired_gx", FieldType::code, 0, "-", "OP_DISP_GX", "gx exceeded its threshold"},
    {"trigger_fired_gy", FieldType::code, 0, "-", "OP_DISP_GY", "gy exceeded its threshold"},
    {"trigger_fired_gz", FieldType::code, 0, "-", "OP_DISP_GZ", "gz exceeded its threshold"},
    {"interrupted_by_user", FieldType::code, 0, "-", "OP_BRK", "acquisition stopped by the user"},
    {"last_mpu_address", FieldType::addr, 0, "byte", "OP_ULT_ADR", "last MPU SRAM address written (-1 none)"},
    {"crash_date", FieldType::text, 7, "-", "OP_AC_DATA", "crash date from GPS, ddmmyy"},
    {"crash_time", FieldType::text, 11, "-", "OP_AC_HORA", "crash UTC time from GPS, hhmmss.sss"},
}};

/// docs/dump-format.md table `grammar:m_header`.
inline constexpr std::array<FieldSpec, 17> imu_header_fields{{
    {"sample_period_us", FieldType::u32, 0, "us", "OP_FREQ", "sample period the firmware ran at (10000 at 100 Hz)"},
    {"smplrt_div", FieldType::u8, 0, "code", "OP_FREQ_AG", "SMPLRT_DIV register (rate = 1 kHz / (1 + div) when 0 < DLPF_CFG < 7)"},
    {"gyro_dlpf_cfg", FieldType::u8, 0, "code", "OP_BW_AG", "CONFIG DLPF_CFG (gyro and temperature)"},
    {"accel_dlpf_cfg", FieldType::u8, 0, "code", "-", "ACCEL_CONFIG_2 A_DLPF_CFG (register 0x1D; no Defs.h slot)"},
    {"accel_fs_code", FieldType::u8, 0, "code", "OP_ESC_AC", "ACCEL_FS_SEL 0..3"},
    {"gyro_fs_code", FieldType::u8, 0, "code", "OP_ESC_GI", "GYRO_FS_SEL 0..3"},
    {"mag_bits", FieldType::u8, 0, "-", "OP_ESC_MG", "AK8963 output bits: 16 (0.15 uT/LSB) or 14 (0.6 uT/LSB), CNTL1 BIT"},
    {"mag_mode", FieldType::u8, 0, "code", "OP_ESC_MG", "AK8963 CNTL1 MODE (2 = continuous 8 Hz, 6 = continuous 100 Hz)"},
    {"asa_x", FieldType::u8, 0, "code", "-", "ASAX read from the fuse ROM at power-on (AK8963 8.3.11)"},
    {"asa_y", FieldType::u8, 0, "code", "-", "ASAY"},
    {"asa_z", FieldType::u8, 0, "code", "-", "ASAZ"},
    {"record_bytes", FieldType::u16, 0, "byte", "MPU_PASSO", "bytes per stored sample (18)"},
    {"ring_start_address", FieldType::u32, 0, "byte", "MPU_ADR_INI", "first byte of the sample area (0x00000)"},
    {"ring_end_address", FieldType::u32, 0, "byte", "MPU_ADR_FIM", "one past the last byte of the area (0x37E60 = 228960)"},
    {"first_address", FieldType::addr, 0, "byte", "-", "address of the oldest valid sample (-1: no samples)"},
    {"last_address", FieldType::addr, 0, "byte", "OP_ULT_ADR", "address of the newest valid sample (-1: no samples)"},
    {"trigger_address", FieldType::addr, 0, "byte", "OP_MPU_ADR", "address of the sample at which the trigger fired (-1: no trigger)"},
}};

/// docs/dump-format.md table `grammar:m_record`.
inline constexpr std::array<FieldSpec, 11> imu_record_fields{{
    {"index", FieldType::u32, 0, "-", "-", "slot number: (address - ring_start_address) / record_bytes"},
    {"address", FieldType::u32, 0, "byte", "MPU_ADR_INI", "SRAM byte address of the slot"},
    {"ax", FieldType::i16, 0, "raw", "-", "ACCEL_XOUT (MPU sensor frame)"},
    {"ay", FieldType::i16, 0, "raw", "-", "ACCEL_YOUT"},
    {"az", FieldType::i16, 0, "raw", "-", "ACCEL_ZOUT"},
    {"gx", FieldType::i16, 0, "raw", "-", "GYRO_XOUT"},
    {"gy", FieldType::i16, 0, "raw", "-", "GYRO_YOUT"},
    {"gz", FieldType::i16, 0, "raw", "-", "GYRO_ZOUT"},
    {"hx", FieldType::i16, 0, "raw", "-", "AK8963 HX (its own frame, ASA not applied)"},
    {"hy", FieldType::i16, 0, "raw", "-", "AK8963 HY"},
    {"hz", FieldType::i16, 0, "raw", "-", "AK8963 HZ"},
}};

/// docs/dump-format.md table `grammar:g_header`.
inline constexpr std::array<FieldSpec, 5> gps_header_fields{{
    {"record_bytes", FieldType::u16, 0, "byte", "GPS_PASSO", "bytes per stored message (128, GPS_DADOS_TAM)"},
    {"ring_start_address", FieldType::u32, 0, "byte", "GPS_ADR_INI", "first byte of the GPS area (0x38000 = 229376)"},
    {"ring_end_address", FieldType::u32, 0, "byte", "GPS_ADR_FIM", "one past the last byte (0x40000 = 262144; Defs.h GPS_ADR_FIM is the last message start)"},
    {"first_address", FieldType::addr, 0, "byte", "-", "oldest valid message (-1: none)"},
    {"last_address", FieldType::addr, 0, "byte", "-", "newest valid message (-1: none)"},
}};

/// docs/dump-format.md table `grammar:g_record`.
inline constexpr std::array<FieldSpec, 21> gps_record_fields{{
    {"index", FieldType::u32, 0, "-", "-", "slot number: (address - ring_start_address) / record_bytes"},
    {"address", FieldType::u32, 0, "byte", "GPS_ADR_INI", "SRAM address of the message"},
    {"mpu_address", FieldType::addr, 0, "byte", "GPS_ADR_SRAM", "MPU sample address when the message was stored (-1 unknown)"},
    {"status", FieldType::token, 1, "-", "GPS_STATUS", "RMC status: A valid, V void"},
    {"utc_time", FieldType::token, 10, "-", "GPS_HORA", "hhmmss.sss"},
    {"date", FieldType::token, 6, "-", "GPS_DATA", "ddmmyy"},
    {"latitude", FieldType::token, 10, "-", "GPS_LAT", "ddmm.mmmm"},
    {"lat_hemisphere", FieldType::token, 1, "-", "GPS_NS", "N or S"},
    {"longitude", FieldType::token, 11, "-", "GPS_LONG", "dddmm.mmmm"},
    {"lon_hemisphere", FieldType::token, 1, "-", "GPS_EW", "E or W"},
    {"speed_knots", FieldType::token, 7, "kn", "GPS_VEL_NOS", "speed over ground (RMC)"},
    {"course_deg", FieldType::token, 7, "deg", "GPS_CURSO", "course over ground, true"},
    {"pdop", FieldType::token, 5, "-", "GPS_PDOP", "GSA PDOP"},
    {"hdop", FieldType::token, 5, "-", "GPS_HDOP", "GSA HDOP"},
    {"vdop", FieldType::token, 5, "-", "GPS_VDOP", "GSA VDOP"},
    {"speed_kmh", FieldType::token, 6, "km/h", "GPS_VEL_KPH", "speed over ground (VTG)"},
    {"speed_unit", FieldType::token, 1, "-", "GPS_VEL_UN", "VTG unit, K"},
    {"fix", FieldType::token, 1, "-", "GPS_FIX", "GGA fix quality / GSA mode"},
    {"satellites", FieldType::token, 2, "-", "GPS_QTD_SAT", "satellites used"},
    {"altitude", FieldType::token, 6, "m", "GPS_ALT", "GGA altitude above MSL"},
    {"altitude_unit", FieldType::token, 1, "-", "GPS_ALT_UN", "M"},
}};
/// Index of the first raw-text field of a g record (after index, address, mpu_address).
inline constexpr std::size_t gps_first_text_field = 3;
inline constexpr std::size_t gps_text_field_count = gps_record_fields.size() - gps_first_text_field;

/// Named-field table of a section (f, l) or of a section's header (m, g).
[[nodiscard]] constexpr std::span<const FieldSpec> named_fields(SectionId s) {
  switch (s) {
    case SectionId::f: return factory_fields;
    case SectionId::l: return poweron_fields;
    case SectionId::m: return imu_header_fields;
    case SectionId::g: return gps_header_fields;
  }
  return {};
}
/// Index of `name` in `table`, if present.
[[nodiscard]] constexpr std::optional<std::size_t> field_index(std::span<const FieldSpec> table,
                                                               std::string_view name) {
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (table[i].name == name) return i;
  }
  return std::nullopt;
}

}  // namespace bbx::parse
