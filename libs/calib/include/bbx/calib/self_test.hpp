#pragma once
// Self-test verdicts. IMU: InvenSense AN-MPU-9250A-03 (the procedure of thesis 2.1.4 and B.6),
// criteria A/B/C; magnetometer: AK8963 datasheet self-test limits (thesis Table 2.2).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace bbx::calib {

/// Inputs as the firmware records them (`#[f f]#`, CF_ST_* fields), axis order ax ay az gx gy gz.
struct ImuSelfTestInput {
  std::array<double, 6> off_mean_raw{};  ///< OS: mean of 200 samples, self-test off (thesis 2.5)
  std::array<double, 6> on_mean_raw{};   ///< ST_OS: mean of 200 samples, self-test on (thesis 2.6)
  std::array<std::uint8_t, 6> st_code{}; ///< SELF_TEST_X/Y/Z_ACCEL, SELF_TEST_X/Y/Z_GYRO
  int accel_fs_code = 0;                 ///< scale during the test (the procedure uses +-2 g)
  int gyro_fs_code = 0;                  ///< the procedure uses +-250 dps
};

struct ImuSelfTestParams {
  // AN-MPU-9250A-03 section 3.2 limits (InvenSense's reference driver uses the same numbers).
  double gyro_min_ratio = 0.5;        ///< criterion A: ST_RESP / ST_OTP > 0.5
  double accel_min_ratio = 0.5;       ///< criterion A: 0.5 < ratio < 1.5
  double accel_max_ratio = 1.5;
  double gyro_min_response_dps = 60.0;   ///< criterion B (ST_CODE = 0): |ST_RESP| >= 60 dps
  double accel_min_response_mg = 225.0;  ///< criterion B: 225 mg <= |ST_RESP| <= 675 mg
  double accel_max_response_mg = 675.0;
  double gyro_max_offset_dps = 20.0;     ///< criterion C: |OS| <= 20 dps
  double accel_max_offset_mg = 500.0;    ///< criterion C: |OS - gravity| <= 500 mg
};

struct AxisVerdict {
  std::string axis;          ///< "ax" .. "gz", "hx" .. "hz"
  double measured = 0.0;     ///< the number the criterion was applied to
  std::string unit;          ///< unit of measured and the limits
  double lower = 0.0;        ///< limits (use -inf/+inf when open)
  double upper = 0.0;
  bool lower_inclusive = false;
  bool upper_inclusive = false;
  std::string criterion;     ///< "A", "B", "C", "AK8963 Table"
  bool passed = false;
  std::string detail;        ///< e.g. "ST_RESP 2750 LSB / ST_OTP 2700 LSB"
};

struct ImuSelfTestResult {
  std::array<double, 6> response_raw{};  ///< ST_RESP = ST_OS - OS (thesis 2.7)
  std::array<double, 6> otp_raw{};       ///< ST_OTP (thesis 2.8), 0 when ST_CODE = 0
  std::vector<AxisVerdict> verdicts;     ///< A or B per axis, then C per axis
  bool passed = false;
};

/// ST_OTP = 2620 / 2^FS * 1.01^(ST_CODE - 1) (thesis 2.8), in LSB at scale FS.
[[nodiscard]] double self_test_otp(std::uint8_t st_code, int fs_code);

[[nodiscard]] ImuSelfTestResult evaluate_imu_self_test(const ImuSelfTestInput& in,
                                                       const ImuSelfTestParams& params = {});

struct MagSelfTestInput {
  std::array<double, 3> h_adj_raw{};  ///< self-test reading with ASA applied (thesis 2.9), counts
  int output_bits = 16;               ///< CNTL1 BIT: 16 or 14
};

struct MagSelfTestResult {
  std::vector<AxisVerdict> verdicts;
  bool passed = false;
  /// The verdict of the thesis's code (B.7: |hx| < 200, -200 < hy <= 200, -3200 < hz < 3200),
  /// kept to show where it differs from the datasheet.
  bool thesis_code_passed = false;
  std::string note;
};

/// AK8963 datasheet self-test limits: 16-bit hx, hy in [-200, 200], hz in [-3200, -800];
/// 14-bit a quarter of those. Throws std::invalid_argument for other output_bits.
[[nodiscard]] MagSelfTestResult evaluate_mag_self_test(const MagSelfTestInput& in);

}  // namespace bbx::calib
