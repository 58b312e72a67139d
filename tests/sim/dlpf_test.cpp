// DLPF model vs the register map's tables (RM-MPU-9250A-00 rev 1.4, registers 26 and 29): the
// -3 dB bandwidth and the delay are measured by driving the filter with sinusoids, independent of
// the design formulas.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include <bbx/sim/dlpf.hpp>

namespace {

using bbx::sim::Dlpf;
using bbx::sim::DlpfSpec;

struct Response {
  double gain;
  double phase_rad;  // output lag, positive
};

/// Steady-state response at f_hz: run 3 s to settle, then project 2 s of output on sin/cos.
Response measure(const DlpfSpec& spec, double f_hz) {
  Dlpf filter(spec);
  filter.reset(0.0);
  const double fs = bbx::sim::internal_rate_hz;
  const double w = 2.0 * std::numbers::pi * f_hz / fs;
  // Settle for at least 3 s and 5 periods, then least-squares fit y = a sin + b cos over >= 2 s
  // and 4 periods (exact for a pure sinusoid, no integer-cycle requirement).
  const int settle = static_cast<int>(std::max(3.0 * fs, 5.0 * fs / f_hz));
  const int n = static_cast<int>(std::max(2.0 * fs, 4.0 * fs / f_hz));
  double ss = 0.0, sc = 0.0, cc = 0.0, ys = 0.0, yc = 0.0;
  for (int k = 0; k < settle + n; ++k) {
    const double y = filter.step(std::sin(w * k));
    if (k >= settle) {
      const double sk = std::sin(w * k), ck = std::cos(w * k);
      ss += sk * sk;
      sc += sk * ck;
      cc += ck * ck;
      ys += y * sk;
      yc += y * ck;
    }
  }
  const double det = ss * cc - sc * sc;
  const double a = (ys * cc - yc * sc) / det;  // y ~ a sin + b cos = g sin(wk - phi)
  const double b = (yc * ss - ys * sc) / det;
  return {std::hypot(a, b), -std::atan2(b, a)};
}

double measured_bandwidth_hz(const DlpfSpec& spec) {
  double lo = 0.2, hi = 499.0;
  for (int i = 0; i < 40; ++i) {
    const double mid = std::sqrt(lo * hi);
    if (measure(spec, mid).gain > std::sqrt(0.5)) lo = mid; else hi = mid;
  }
  return std::sqrt(lo * hi);
}

double measured_delay_s(const DlpfSpec& spec) {
  const double f = spec.bandwidth_hz / 20.0;  // low frequency: phase / w = group delay
  return measure(spec, f).phase_rad / (2.0 * std::numbers::pi * f);
}

struct Row {
  const char* name;
  bool accel;
  int code;
  double table_bandwidth_hz;  // typed from the register map, not read from the code under test
  double table_delay_s;
};

class DlpfTable : public ::testing::TestWithParam<Row> {};

TEST_P(DlpfTable, BandwidthAndDelayWithin10Percent) {
  const Row& row = GetParam();
  const auto spec = row.accel ? bbx::sim::accel_dlpf_spec(row.code) : bbx::sim::gyro_dlpf_spec(row.code);
  ASSERT_TRUE(spec.has_value());
  EXPECT_DOUBLE_EQ(spec->bandwidth_hz, row.table_bandwidth_hz);
  EXPECT_DOUBLE_EQ(spec->delay_s, row.table_delay_s);
  const double bw = measured_bandwidth_hz(*spec);
  const double delay = measured_delay_s(*spec);
  RecordProperty("measured_bandwidth_hz", std::to_string(bw));
  RecordProperty("measured_delay_ms", std::to_string(delay * 1e3));
  EXPECT_NEAR(bw, row.table_bandwidth_hz, 0.10 * row.table_bandwidth_hz) << row.name;
  EXPECT_NEAR(delay, row.table_delay_s, 0.10 * row.table_delay_s) << row.name;
  std::printf("[ dlpf ] %-8s code %d: bandwidth %.2f Hz (table %.2f), delay %.3f ms (table %.3f)\n",
              row.name, row.code, bw, row.table_bandwidth_hz, delay * 1e3, row.table_delay_s * 1e3);
}

INSTANTIATE_TEST_SUITE_P(
    RegisterMap, DlpfTable,
    ::testing::Values(Row{"gyro", false, 1, 184.0, 2.9e-3}, Row{"gyro", false, 2, 92.0, 3.9e-3},
                      Row{"gyro", false, 3, 41.0, 5.9e-3}, Row{"gyro", false, 4, 20.0, 9.9e-3},
                      Row{"gyro", false, 5, 10.0, 17.85e-3}, Row{"gyro", false, 6, 5.0, 33.48e-3},
                      Row{"accel", true, 1, 218.1, 1.88e-3}, Row{"accel", true, 2, 99.0, 2.88e-3},
                      Row{"accel", true, 3, 44.8, 4.88e-3}, Row{"accel", true, 4, 21.2, 8.87e-3},
                      Row{"accel", true, 5, 10.2, 16.83e-3}, Row{"accel", true, 6, 5.05, 32.48e-3}),
    [](const ::testing::TestParamInfo<Row>& p) {
      return std::string(p.param.name) + "_code" + std::to_string(p.param.code);
    });

TEST(Dlpf, UnitDcGainAndNoStartTransientAfterReset) {
  Dlpf f(*bbx::sim::gyro_dlpf_spec(6));
  f.reset(3.25);
  for (int k = 0; k < 100; ++k) EXPECT_NEAR(f.step(3.25), 3.25, 1e-12);
}

}  // namespace
