// fuse(): chunked processing equals one pass (bit for bit), sample period from the time base,
// input validation, and deterministic CSV formatting.
#include <cstring>
#include <sstream>

#include <gtest/gtest.h>

#include <bbx/fusion/fuse.hpp>
#include <bbx/fusion/orientation_csv.hpp>
#include <bbx/fusion/sample_period.hpp>

#include "static_data.hpp"

namespace {

std::vector<bbx::imu::ImuSample> moving_samples() {
  // Static data with a superimposed rotation rate, so the state changes a lot between chunks.
  auto s = bbx::fusion::test::static_samples(
      bbx::fusion::quaternion_from_euler_zyx_deg({10, 20, 30}), 12.0, 100.0, 5);
  for (std::size_t k = 0; k < s.size(); ++k)
    s[k].gyro_rads += Eigen::Vector3d(std::sin(0.01 * static_cast<double>(k)), 0.5, -0.3);
  return s;
}

class Chunked : public ::testing::TestWithParam<bbx::fusion::FusionMode> {};

TEST_P(Chunked, EqualsWholeLogBitForBit) {
  const auto samples = moving_samples();
  bbx::fusion::FuseParams p;
  p.mode = GetParam();
  p.alignment = bbx::fusion::Alignment::seed();
  const auto whole = bbx::fusion::fuse(samples, p);
  p.sample_period_s = whole.sample_period_s;  // a chunk's own time base is shorter
  std::vector<bbx::fusion::OrientationSample> joined;
  std::optional<bbx::fusion::MadgwickState> state;
  const std::size_t cuts[] = {0, 1, 437, 438, 900, samples.size()};
  for (std::size_t i = 0; i + 1 < std::size(cuts); ++i) {
    p.resume_from = state;
    const auto part = bbx::fusion::fuse(
        std::span(samples).subspan(cuts[i], cuts[i + 1] - cuts[i]), p);
    joined.insert(joined.end(), part.samples.begin(), part.samples.end());
    state = part.final_state;
  }
  ASSERT_EQ(joined.size(), whole.samples.size());
  for (std::size_t k = 0; k < joined.size(); ++k) {
    ASSERT_EQ(std::memcmp(joined[k].nwu_from_f.coeffs().data(),
                          whole.samples[k].nwu_from_f.coeffs().data(), 4 * sizeof(double)), 0)
        << "sample " << k;
    ASSERT_EQ(joined[k].euler, whole.samples[k].euler);
  }
  EXPECT_EQ(*state, whole.final_state);
}

INSTANTIATE_TEST_SUITE_P(Modes, Chunked,
                         ::testing::Values(bbx::fusion::FusionMode::imu, bbx::fusion::FusionMode::marg));

TEST(SamplePeriod, FromTimeBase) {
  std::vector<double> t;
  for (int k = 0; k < 500; ++k) t.push_back(std::stod(std::to_string(k * 0.01).substr(0, 6)));
  auto e = bbx::fusion::estimate_sample_period(t);
  EXPECT_EQ(e.sample_period_s, 0.01);  // snapped to exactly 1/100 Hz
  EXPECT_EQ(e.irregular_steps, 0u);
  t.erase(t.begin() + 200, t.begin() + 203);  // a 40 ms gap
  e = bbx::fusion::estimate_sample_period(t);
  EXPECT_EQ(e.sample_period_s, 0.01);
  EXPECT_EQ(e.irregular_steps, 1u);
  EXPECT_NEAR(e.max_step_s, 0.04, 1e-12);
  const std::vector<double> odd{0.0, 0.0123, 0.0246, 0.0369};
  EXPECT_NEAR(bbx::fusion::estimate_sample_period(odd).sample_period_s, 0.0123, 1e-15);
  const std::vector<double> backwards{0.0, 0.01, 0.02, 0.015, 0.03};
  EXPECT_EQ(bbx::fusion::estimate_sample_period(backwards).non_increasing_steps, 1u);
  EXPECT_THROW((void)bbx::fusion::estimate_sample_period(std::vector<double>{1.0}), std::invalid_argument);
  EXPECT_THROW((void)bbx::fusion::estimate_sample_period(std::vector<double>{1.0, 1.0, 1.0}),
               std::invalid_argument);
}

TEST(Fuse, RejectsBadInputAndParams) {
  auto samples = moving_samples();
  bbx::fusion::FuseParams p;
  p.madgwick.beta = -1.0;
  EXPECT_THROW((void)bbx::fusion::fuse(samples, p), std::invalid_argument);
  p = {};
  p.mode = bbx::fusion::FusionMode::imu;
  p.init = bbx::fusion::InitMode::ecompass;
  EXPECT_FALSE(p.validate().empty());  // e-compass needs the magnetometer
  p = {};
  samples[10].gyro_rads.y() = std::nan("");
  try {
    (void)bbx::fusion::fuse(samples, p);
    FAIL() << "non-finite input accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("index 10"), std::string::npos) << e.what();
  }
  // IMU mode ignores a non-finite magnetometer.
  samples[10].gyro_rads.y() = 0.0;
  samples[11].mag_uT.x() = std::nan("");
  p.mode = bbx::fusion::FusionMode::imu;
  EXPECT_NO_THROW((void)bbx::fusion::fuse(samples, p));
}

TEST(OrientationCsv, ExactBytes) {
  bbx::fusion::FusionResult r;
  bbx::fusion::OrientationSample a;
  a.index = 7;
  a.t_s = -0.01;
  a.nwu_from_f = Eigen::Quaterniond(0.5, -0.5, 0.5, -0.5);
  a.euler = {1.5, -2.25, 179.999999999};
  r.samples = {a};
  std::ostringstream out;
  bbx::fusion::write_orientation_csv(out, r);
  EXPECT_EQ(out.str(),
            "index,t_s,qw,qx,qy,qz,roll_deg,pitch_deg,yaw_deg\n"
            "7,-0.010000,0.500000000000000,-0.500000000000000,0.500000000000000,"
            "-0.500000000000000,1.500000000,-2.250000000,179.999999999\n");
}

}  // namespace
