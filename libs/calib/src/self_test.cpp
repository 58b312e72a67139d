#include <bbx/calib/self_test.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>

namespace bbx::calib {

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr std::array<const char*, 6> imu_axes{"ax", "ay", "az", "gx", "gy", "gz"};

// Built by construction rather than member assignment of string literals, which trips GCC 12's
// false -Wrestrict positive (GCC bug 105329) at -O3.
AxisVerdict verdict(const char* axis, const char* criterion, const char* unit) {
  AxisVerdict v{std::string(axis), 0.0, std::string(unit), 0.0, 0.0, false, false,
                std::string(criterion), false, std::string()};
  return v;
}
}  // namespace

double self_test_otp(std::uint8_t st_code, int fs_code) {
  if (st_code == 0) return 0.0;
  return 2620.0 / static_cast<double>(1 << fs_code) *
         std::pow(1.01, static_cast<double>(st_code) - 1.0);
}

ImuSelfTestResult evaluate_imu_self_test(const ImuSelfTestInput& in,
                                         const ImuSelfTestParams& p) {
  const auto accel_lsb_g = imu::accel_lsb_per_g(in.accel_fs_code);
  const auto gyro_lsb_dps = imu::gyro_lsb_per_dps(in.gyro_fs_code);
  if (!accel_lsb_g || !gyro_lsb_dps) throw std::invalid_argument("self-test: bad full-scale code");
  ImuSelfTestResult r;
  bool all = true;
  for (std::size_t i = 0; i < 6; ++i) {
    const bool gyro = i >= 3;
    r.response_raw[i] = in.on_mean_raw[i] - in.off_mean_raw[i];  // thesis 2.7
    r.otp_raw[i] = self_test_otp(in.st_code[i], gyro ? in.gyro_fs_code : in.accel_fs_code);
    const bool crit_a = in.st_code[i] != 0;
    AxisVerdict v = verdict(imu_axes[i], crit_a ? "A" : "B",
                            crit_a ? "ratio" : (gyro ? "dps" : "mg"));
    if (crit_a) {
      v.measured = r.response_raw[i] / r.otp_raw[i];
      v.lower = gyro ? p.gyro_min_ratio : p.accel_min_ratio;
      v.upper = gyro ? inf : p.accel_max_ratio;
      v.passed = v.measured > v.lower && v.measured < v.upper;
      v.detail = fmt::format("ST_RESP {:.1f} LSB / ST_OTP {:.1f} LSB (ST_CODE {})",
                             r.response_raw[i], r.otp_raw[i], in.st_code[i]);
    } else if (gyro) {
      v.measured = std::abs(r.response_raw[i]) / *gyro_lsb_dps;
      v.lower = p.gyro_min_response_dps;
      v.upper = inf;
      v.lower_inclusive = true;
      v.passed = v.measured >= v.lower;
      v.detail = "ST_CODE 0: absolute response |ST_RESP|";
    } else {
      v.measured = std::abs(r.response_raw[i]) / *accel_lsb_g * 1000.0;
      v.lower = p.accel_min_response_mg;
      v.upper = p.accel_max_response_mg;
      v.lower_inclusive = v.upper_inclusive = true;
      v.passed = v.measured >= v.lower && v.measured <= v.upper;
      v.detail = "ST_CODE 0: absolute response |ST_RESP|";
    }
    all = all && v.passed;
    r.verdicts.push_back(v);
  }
  // Criterion C: offsets with the self-test off. The accelerometer axis carrying gravity (the
  // largest |OS|) has 1 g removed with its sign, as the reference driver does for z.
  // If no axis reads more than 0.5 g the device was not lying on a face; nothing is removed.
  std::size_t g_axis = 0;
  for (std::size_t i = 1; i < 3; ++i) {
    if (std::abs(in.off_mean_raw[i]) > std::abs(in.off_mean_raw[g_axis])) g_axis = i;
  }
  const bool gravity_on_axis = std::abs(in.off_mean_raw[g_axis]) / *accel_lsb_g > 0.5;
  for (std::size_t i = 0; i < 6; ++i) {
    const bool gyro = i >= 3;
    AxisVerdict v = verdict(imu_axes[i], "C", gyro ? "dps" : "mg");
    v.lower_inclusive = v.upper_inclusive = true;
    if (gyro) {
      v.measured = in.off_mean_raw[i] / *gyro_lsb_dps;
      v.lower = -p.gyro_max_offset_dps;
      v.upper = p.gyro_max_offset_dps;
      v.detail = "offset with self-test off";
    } else {
      double os_g = in.off_mean_raw[i] / *accel_lsb_g;
      const bool vertical = gravity_on_axis && i == g_axis;
      if (vertical) os_g -= std::copysign(1.0, os_g);
      v.measured = os_g * 1000.0;
      v.lower = -p.accel_max_offset_mg;
      v.upper = p.accel_max_offset_mg;
      v.detail = vertical ? "offset with self-test off, 1 g removed (vertical axis)"
                          : (gravity_on_axis ? "offset with self-test off"
                                             : "offset with self-test off (no axis carries gravity)");
    }
    v.passed = std::abs(v.measured) <= v.upper;
    all = all && v.passed;
    r.verdicts.push_back(v);
  }
  r.passed = all;
  return r;
}

MagSelfTestResult evaluate_mag_self_test(const MagSelfTestInput& in) {
  double q = 0.0;
  if (in.output_bits == 16) {
    q = 1.0;
  } else if (in.output_bits == 14) {
    q = 0.25;
  } else {
    throw std::invalid_argument("mag self-test: output_bits must be 16 or 14");
  }
  MagSelfTestResult r;
  const std::array<double, 3> lo{-200.0 * q, -200.0 * q, -3200.0 * q};
  const std::array<double, 3> hi{200.0 * q, 200.0 * q, -800.0 * q};
  const std::array<const char*, 3> names{"hx", "hy", "hz"};
  bool all = true;
  for (std::size_t i = 0; i < 3; ++i) {
    AxisVerdict v = verdict(names[i], "AK8963 datasheet (thesis Table 2.2)", "LSB");
    v.measured = in.h_adj_raw[i];
    v.lower = lo[i];
    v.upper = hi[i];
    v.lower_inclusive = v.upper_inclusive = true;
    v.passed = v.measured >= v.lower && v.measured <= v.upper;
    v.detail = fmt::format("{}-bit output, ASA applied", in.output_bits);
    all = all && v.passed;
    r.verdicts.push_back(v);
  }
  r.passed = all;
  const auto& h = in.h_adj_raw;
  // Thesis B.7 (mpu_mag_self_test), literally.
  r.thesis_code_passed = !(h[0] <= -200 || h[0] >= 200) && !(h[1] <= -200 || h[1] > 200) &&
                         !(h[2] <= -3200 || h[2] >= 3200);
  if (r.passed != r.thesis_code_passed) {
    r.note = fmt::format(
        "the thesis firmware (B.7, -3200 < hz < 3200) would report {}; the datasheet limits "
        "(Table 2.2) give {} — bbx follows the datasheet",
        r.thesis_code_passed ? "PASS" : "FAIL", r.passed ? "PASS" : "FAIL");
  }
  return r;
}

}  // namespace bbx::calib
