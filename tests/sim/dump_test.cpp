// The simulator's dump goes through the real parser (libs/parse) without diagnostics and gives back
// the simulated register values, in chronological order, with the trigger at the crash.
#include <gtest/gtest.h>

#include <bbx/parse/dump.hpp>
#include <bbx/sim/dump.hpp>
#include <bbx/sim/offline_run.hpp>

#include "test_support.hpp"

namespace bbx::sim {
namespace {

void check_roundtrip(const SimResult& r, const DumpParams& p, std::size_t expect_kept) {
  const std::string text = write_dump(r, p);
  const bbx::parse::ParseResult parsed = bbx::parse::parse_dump(text);
  EXPECT_EQ(parsed.error_count(), 0u);
  ASSERT_EQ(parsed.imu.samples.size(), expect_kept);
  const std::size_t oldest = r.samples.size() - expect_kept;
  for (std::size_t i = 0; i < expect_kept; ++i) {
    const auto& a = parsed.imu.samples[i];
    const auto& b = r.samples[oldest + i];
    ASSERT_EQ(a.accel_raw, b.accel_raw) << i;
    ASSERT_EQ(a.gyro_raw, b.gyro_raw) << i;
    ASSERT_EQ(a.mag_raw, b.mag_raw) << i;
  }
  if (!r.crashes.empty()) {
    ASSERT_TRUE(parsed.imu.trigger_sample.has_value());
    const double t_trigger = r.samples[oldest + *parsed.imu.trigger_sample].t_s;
    EXPECT_GE(t_trigger, r.crashes.front().t0_s - 1e-9);
    EXPECT_LT(t_trigger, r.crashes.front().t0_s + 0.01);
  }
}

TEST(Dump, ParsesBackToTheSimulatedRegisters) {
  const SimResult r = simulate(test::bundled("side_impact"), 8);
  check_roundtrip(r, DumpParams{}, r.samples.size());
}

TEST(Dump, WrappedRingKeepsTheLatestSamples) {
  const SimResult r = simulate(test::bundled("side_impact"), 8);
  DumpParams small;
  small.ring_end_address = 18 * 1000;  // 1000 slots: the ring wraps
  check_roundtrip(r, small, 1000);
}

}  // namespace
}  // namespace bbx::sim
