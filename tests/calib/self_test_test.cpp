// Self-test verdicts on constructed factory-record values (AN-MPU-9250A-03 criteria A/B/C;
// AK8963 datasheet limits = thesis Table 2.2), including the thesis's own example printout.
#include <gtest/gtest.h>

#include <cmath>

#include <bbx/calib/self_test.hpp>

namespace bbx::calib {
namespace {

const AxisVerdict& find(const std::vector<AxisVerdict>& vs, const std::string& axis,
                        const std::string& criterion) {
  for (const auto& v : vs) {
    if (v.axis == axis && v.criterion == criterion) return v;
  }
  throw std::runtime_error("no verdict " + axis + " " + criterion);
}

TEST(SelfTestOtp, Equation28) {
  EXPECT_DOUBLE_EQ(self_test_otp(1, 0), 2620.0);
  EXPECT_DOUBLE_EQ(self_test_otp(2, 0), 2620.0 * 1.01);
  EXPECT_DOUBLE_EQ(self_test_otp(1, 1), 1310.0);
  EXPECT_NEAR(self_test_otp(0xA8, 0), 2620.0 * std::pow(1.01, 167.0), 1e-9);
  EXPECT_DOUBLE_EQ(self_test_otp(0, 0), 0.0);
}

// A healthy device: responses equal to ST_OTP, level (1 g on +z), small offsets.
ImuSelfTestInput healthy() {
  ImuSelfTestInput in;
  in.st_code = {0xA8, 0xAC, 0xB0, 0x66, 0x68, 0x70};
  in.off_mean_raw = {179.0, 314.0, 16384.0 + 2184.0, 67.0, 67.0, 44.0};
  for (std::size_t i = 0; i < 6; ++i) {
    in.on_mean_raw[i] = in.off_mean_raw[i] + self_test_otp(in.st_code[i], 0);
  }
  return in;
}

TEST(ImuSelfTest, HealthyDevicePassesAAndC) {
  const ImuSelfTestResult r = evaluate_imu_self_test(healthy());
  EXPECT_TRUE(r.passed);
  ASSERT_EQ(r.verdicts.size(), 12u);
  EXPECT_NEAR(find(r.verdicts, "gx", "A").measured, 1.0, 1e-12);
  // z carries gravity: criterion C sees 2184 counts = 133.3 mg, not 1.13 g.
  EXPECT_NEAR(find(r.verdicts, "az", "C").measured, 2184.0 / 16.384, 1e-9);
  EXPECT_NEAR(find(r.verdicts, "gx", "C").measured, 67.0 / 131.0, 1e-12);
}

TEST(ImuSelfTest, CriterionALimits) {
  struct Row {
    std::size_t axis;
    double ratio;
    bool pass;
  };
  // gyro: ratio > 0.5; accel: 0.5 < ratio < 1.5 (both strict).
  const Row rows[] = {{3, 0.51, true}, {3, 0.5, false}, {3, 0.4, false}, {3, 3.0, true},
                      {0, 0.51, true}, {0, 0.5, false}, {0, 1.49, true}, {0, 1.5, false},
                      {2, 1.6, false}};
  const char* names[] = {"ax", "ay", "az", "gx", "gy", "gz"};
  for (const Row& row : rows) {
    ImuSelfTestInput in = healthy();
    in.on_mean_raw[row.axis] = in.off_mean_raw[row.axis] + row.ratio * self_test_otp(in.st_code[row.axis], 0);
    const ImuSelfTestResult r = evaluate_imu_self_test(in);
    const AxisVerdict& v = find(r.verdicts, names[row.axis], "A");
    EXPECT_EQ(v.passed, row.pass) << names[row.axis] << " ratio " << row.ratio;
    EXPECT_EQ(r.passed, row.pass) << names[row.axis] << " ratio " << row.ratio;
  }
}

TEST(ImuSelfTest, CriterionBWhenTheFactoryCodeIsZero) {
  ImuSelfTestInput in = healthy();
  in.st_code[1] = 0;  // ay
  in.st_code[4] = 0;  // gy
  in.on_mean_raw[1] = in.off_mean_raw[1] + 0.400 * 16384.0;  // 400 mg: inside 225..675
  in.on_mean_raw[4] = in.off_mean_raw[4] + 70.0 * 131.0;     // 70 dps >= 60
  ImuSelfTestResult r = evaluate_imu_self_test(in);
  EXPECT_TRUE(r.passed);
  EXPECT_NEAR(find(r.verdicts, "ay", "B").measured, 400.0, 1e-9);
  in.on_mean_raw[1] = in.off_mean_raw[1] + 0.700 * 16384.0;  // 700 mg > 675
  in.on_mean_raw[4] = in.off_mean_raw[4] + 50.0 * 131.0;     // 50 dps < 60
  r = evaluate_imu_self_test(in);
  EXPECT_FALSE(r.passed);
  EXPECT_FALSE(find(r.verdicts, "ay", "B").passed);
  EXPECT_FALSE(find(r.verdicts, "gy", "B").passed);
}

TEST(ImuSelfTest, CriterionCOffsets) {
  ImuSelfTestInput in = healthy();
  in.off_mean_raw[5] = 25.0 * 131.0;  // gz offset 25 dps > 20
  in.on_mean_raw[5] = in.off_mean_raw[5] + self_test_otp(in.st_code[5], 0);
  in.off_mean_raw[0] = 0.6 * 16384.0;  // ax offset 600 mg > 500
  in.on_mean_raw[0] = in.off_mean_raw[0] + self_test_otp(in.st_code[0], 0);
  const ImuSelfTestResult r = evaluate_imu_self_test(in);
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(find(r.verdicts, "gz", "A").passed);
  EXPECT_FALSE(find(r.verdicts, "gz", "C").passed);
  EXPECT_FALSE(find(r.verdicts, "ax", "C").passed);
  EXPECT_TRUE(find(r.verdicts, "az", "C").passed);
}

TEST(ImuSelfTest, NoGravityAxisMeansNothingIsRemoved) {
  ImuSelfTestInput in = healthy();
  in.off_mean_raw[2] = 102.0;  // no axis carries 1 g (not lying on a face)
  in.on_mean_raw[2] = in.off_mean_raw[2] + self_test_otp(in.st_code[2], 0);
  const ImuSelfTestResult r = evaluate_imu_self_test(in);
  EXPECT_NEAR(find(r.verdicts, "az", "C").measured, 102.0 / 16.384, 1e-9);
  EXPECT_TRUE(r.passed);
}

TEST(MagSelfTest, ThesisExampleFailsTheDatasheetLimits) {
  // Thesis Figure 4.2: hx=+3 hy=-1 hz=-743 (16-bit, ASA applied), reported there as a pass.
  const MagSelfTestResult r = evaluate_mag_self_test({{3.0, -1.0, -743.0}, 16});
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(r.verdicts[0].passed);
  EXPECT_TRUE(r.verdicts[1].passed);
  EXPECT_FALSE(r.verdicts[2].passed);
  EXPECT_DOUBLE_EQ(r.verdicts[2].lower, -3200.0);
  EXPECT_DOUBLE_EQ(r.verdicts[2].upper, -800.0);
  EXPECT_TRUE(r.thesis_code_passed);  // B.7 checks -3200 < hz < 3200
  EXPECT_NE(r.note.find("datasheet"), std::string::npos);
  // Figure 3.5's printout (hz = -737) likewise.
  EXPECT_FALSE(evaluate_mag_self_test({{-3.0, -1.0, -737.0}, 16}).passed);
}

TEST(MagSelfTest, LimitsAreInclusiveAndScaleWithOutputBits) {
  struct Row {
    std::array<double, 3> h;
    int bits;
    bool pass;
  };
  const Row rows[] = {{{12, -18, -1350}, 16, true},  {{200, -200, -800}, 16, true},
                      {{201, 0, -1000}, 16, false},  {{0, -201, -1000}, 16, false},
                      {{0, 0, -799}, 16, false},     {{0, 0, -3200}, 16, true},
                      {{0, 0, -3201}, 16, false},    {{50, -50, -200}, 14, true},
                      {{51, 0, -300}, 14, false},    {{0, 0, -190}, 14, false},
                      {{0, 0, -800}, 14, true},      {{0, 0, -801}, 14, false}};
  for (const Row& row : rows) {
    EXPECT_EQ(evaluate_mag_self_test({row.h, row.bits}).passed, row.pass)
        << row.h[0] << " " << row.h[1] << " " << row.h[2] << " @" << row.bits;
  }
  EXPECT_THROW((void)evaluate_mag_self_test({{0, 0, 0}, 12}), std::invalid_argument);
}

}  // namespace
}  // namespace bbx::calib
