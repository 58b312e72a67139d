// fuse_blocks(): a log handed over in blocks gives exactly fuse()'s outputs over the whole log
// (bit for bit), for every filter and both initialisations, whatever the block size, including an
// e-compass window that spans blocks; the same error naming the same sample; the period required.
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <bbx/fusion/fuse.hpp>

#include "static_data.hpp"

namespace bbx::fusion {
namespace {

// 3 s at rest (an e-compass window), then turning: the state changes a lot between blocks.
std::vector<imu::ImuSample> log_samples() {
  auto s = test::static_samples(quaternion_from_euler_zyx_deg({10, 20, 30}), 12.0, 100.0, 9);
  for (std::size_t k = 300; k < s.size(); ++k)
    s[k].gyro_rads += Eigen::Vector3d(std::sin(0.01 * static_cast<double>(k)), 0.5, -0.3);
  return s;
}

struct Run {
  std::vector<OrientationSample> out;
  FusionResult result;
};

// Blocks of `block` samples, each copied into one reused buffer that is overwritten before the
// next block (a filter that kept a block past its life would read garbage).
Run run_blocks(const std::vector<imu::ImuSample>& log, std::size_t block, const FuseParams& p) {
  std::vector<imu::ImuSample> buffer;
  std::size_t at = 0;
  Run run;
  run.result = fuse_blocks(
      [&]() -> std::span<const imu::ImuSample> {
        buffer.assign(buffer.size(), imu::ImuSample{});
        const std::size_t n = std::min(block, log.size() - at);
        buffer.assign(log.begin() + static_cast<std::ptrdiff_t>(at),
                      log.begin() + static_cast<std::ptrdiff_t>(at + n));
        at += n;
        return buffer;
      },
      p, [&](const OrientationSample& s) { run.out.push_back(s); });
  return run;
}

void expect_same(const Run& blocks, const FusionResult& whole, const std::string& what) {
  ASSERT_EQ(blocks.out.size(), whole.samples.size()) << what;
  for (std::size_t k = 0; k < blocks.out.size(); ++k) {
    ASSERT_EQ(std::memcmp(blocks.out[k].nwu_from_f.coeffs().data(),
                          whole.samples[k].nwu_from_f.coeffs().data(), 4 * sizeof(double)), 0)
        << what << ", sample " << k;
    ASSERT_EQ(blocks.out[k].euler, whole.samples[k].euler) << what;
    ASSERT_EQ(blocks.out[k].index, whole.samples[k].index) << what;
    ASSERT_EQ(blocks.out[k].outcome, whole.samples[k].outcome) << what;
  }
  EXPECT_EQ(blocks.result.initial_state, whole.initial_state) << what;
  EXPECT_EQ(blocks.result.final_state, whole.final_state) << what;
  EXPECT_EQ(blocks.result.updates, whole.updates) << what;
  EXPECT_EQ(blocks.result.ecompass.has_value(), whole.ecompass.has_value()) << what;
  if (whole.ecompass) {
    EXPECT_EQ(blocks.result.ecompass->samples_used, whole.ecompass->samples_used) << what;
  }
}

TEST(FuseBlocks, EqualsTheWholeLogForEveryFilterInitAndBlockSize) {
  const auto log = log_samples();
  for (const auto filter : {FilterKind::madgwick, FilterKind::mahony, FilterKind::bbx, FilterKind::bbx_offline}) {
    for (const auto init : {InitMode::identity, InitMode::ecompass}) {
      FuseParams p;
      p.filter = filter;
      p.init = init;
      p.ecompass.window_s = 2.5;  // 250 samples: spans blocks of 1, 7 and 100
      p.alignment = Alignment::none();
      const FusionResult whole = fuse(log, p);
      p.sample_period_s = whole.sample_period_s;
      for (const std::size_t block : {std::size_t{1}, std::size_t{7}, std::size_t{100}, std::size_t{250},
                                      std::size_t{4096}, log.size()}) {
        expect_same(run_blocks(log, block, p), whole,
                    std::string(filter_name(filter)) + (init == InitMode::ecompass ? " ecompass" : " identity") +
                        " block " + std::to_string(block));
      }
    }
  }
}

TEST(FuseBlocks, SameErrorAsTheWholeLog) {
  auto log = log_samples();
  log[333].accel_mps2.x() = 1e6;  // physically impossible
  FuseParams p;
  p.alignment = Alignment::none();
  std::string whole_error;
  try {
    (void)fuse(log, p);
  } catch (const std::invalid_argument& e) {
    whole_error = e.what();
  }
  ASSERT_NE(whole_error.find("sample 333"), std::string::npos) << whole_error;
  p.sample_period_s = 0.01;
  for (const std::size_t block : {std::size_t{1}, std::size_t{100}, std::size_t{500}}) {
    try {
      (void)run_blocks(log, block, p);
      FAIL() << "impossible sample accepted, block " << block;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), whole_error) << "block " << block;
    }
  }
}

TEST(FuseBlocks, NeedsTheSamplePeriod) {
  const auto log = log_samples();
  FuseParams p;
  EXPECT_THROW((void)run_blocks(log, 100, p), std::invalid_argument);
}

}  // namespace
}  // namespace bbx::fusion
