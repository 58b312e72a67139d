// Determinism (acceptance 4): same scenario + seed -> byte-identical outputs; another seed changes
// the noise but not the truth; processing in chunks equals processing in one go.
#include <sstream>

#include <gtest/gtest.h>

#include <bbx/sim/csv.hpp>
#include <bbx/sim/offline_run.hpp>
#include <bbx/sim/device_model.hpp>

#include "test_support.hpp"

namespace bbx::sim {
namespace {

struct Outputs {
  std::string truth, samples, nmea;
};

Outputs run(const Scenario& s, std::uint64_t seed) {
  const SimResult r = simulate(s, seed);
  std::ostringstream t, x, n;
  write_truth_csv(t, r);
  write_samples_csv(x, r);
  write_nmea(n, r);
  return {t.str(), x.str(), n.str()};
}

TEST(Determinism, SameSeedGivesIdenticalBytes) {
  const Scenario s = test::bundled("side_impact");
  const Outputs a = run(s, 42);
  const Outputs b = run(s, 42);
  EXPECT_EQ(a.truth, b.truth);
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_EQ(a.nmea, b.nmea);
  EXPECT_GT(a.samples.size(), 100000u);
}

TEST(Determinism, OtherSeedChangesNoiseNotTruth) {
  const Scenario s = test::bundled("side_impact");
  const Outputs a = run(s, 42);
  const Outputs b = run(s, 43);
  EXPECT_EQ(a.truth, b.truth);
  EXPECT_NE(a.samples, b.samples);
  EXPECT_NE(a.nmea, b.nmea);
  const SimResult ra = simulate(s, 42), rb = simulate(s, 43);
  int differ = 0;
  double max_diff_counts = 0.0;
  for (std::size_t i = 0; i < ra.samples.size(); ++i) {
    differ += ra.samples[i].gyro_raw == rb.samples[i].gyro_raw ? 0 : 1;
    for (std::size_t k = 0; k < 3; ++k) {
      max_diff_counts = std::max(max_diff_counts,
          std::abs(double(ra.samples[i].accel_raw.xyz[k]) - double(rb.samples[i].accel_raw.xyz[k])));
    }
  }
  EXPECT_GT(differ, static_cast<int>(ra.samples.size() / 2));
  EXPECT_LT(max_diff_counts, 200.0);  // noise-sized differences only (8 g: 4096 LSB/g)
}

TEST(Determinism, OnlineChunkingDoesNotChangeRegisters) {
  const Scenario s = test::bundled("rollover");
  DeviceModel fine(s, 5), coarse(s, 5);
  const MpuConfig cfg = MpuConfig::from_codes(2, 3, 3, 3, 9);
  const MagConfig mag{0x16, 0x00};
  fine.set_mpu_config(cfg);
  coarse.set_mpu_config(cfg);
  fine.set_mag_config(mag);
  coarse.set_mag_config(mag);
  for (int tick = 1; tick <= 2000; ++tick) {
    const double t = tick * 0.01;
    for (int k = 9; k >= 0; --k) fine.advance_to(t - k * 0.001);  // 1 ms steps
    coarse.advance_to(t);
    const MpuOutput a = fine.mpu_sample(cfg), b = coarse.mpu_sample(cfg);
    ASSERT_EQ(a.registers(), b.registers()) << t;
    ASSERT_EQ(fine.mag_sample(mag).registers(), coarse.mag_sample(mag).registers()) << t;
    fine.mag_data_read();
    coarse.mag_data_read();
  }
}

}  // namespace
}  // namespace bbx::sim
