// Part 563.5 definitions on constructed pulses, independent of the simulator: rectangular and
// haversine pulses at, just above (+1 %) and just below (-1 %) each threshold. Samples at 100 Hz,
// zero-order hold (docs/bbx-event.md "Definitions").
#include <bbx/event/part563.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

namespace {

using bbx::event::DeltaVTrack;
using bbx::event::find_events;
constexpr double kDt = 0.01;
constexpr double kKmh = 1.0 / 3.6;

/// n zero samples, then pulses added by the helpers below.
struct Record {
  std::vector<double> lon, lat;
  explicit Record(std::size_t n) : lon(n, 0.0), lat(n, 0.0) {}
  void rect(std::vector<double>& a, std::size_t k0, std::size_t n, double dv_mps) {
    for (std::size_t k = k0; k < k0 + n; ++k) a[k] += dv_mps / (static_cast<double>(n) * kDt);
  }
  /// Haversine of n samples (sampled at its zeros and inside): the rectangle sum is exact.
  void haversine(std::vector<double>& a, std::size_t k0, std::size_t n, double dv_mps) {
    const double peak = 2.0 * dv_mps / (static_cast<double>(n) * kDt);
    for (std::size_t i = 0; i < n; ++i) {
      const double s = std::sin(std::numbers::pi * static_cast<double>(i) / static_cast<double>(n));
      a[k0 + i] += peak * s * s;
    }
  }
  [[nodiscard]] DeltaVTrack track() const { return DeltaVTrack(0.0, kDt, lon, lat); }
};

TEST(Part563, TrackIntegratesTheZeroOrderHold) {
  Record r(100);
  r.rect(r.lon, 10, 15, 8.0 * kKmh);
  const DeltaVTrack t = r.track();
  // Sample k holds over [k dt - dt/2, k dt + dt/2): the pulse spans [0.095, 0.245).
  EXPECT_NEAR(t.long_at(0.095), 0.0, 1e-12);
  EXPECT_NEAR(t.long_at(0.245), 8.0 * kKmh, 1e-12);
  EXPECT_NEAR(t.long_at(0.170), 4.0 * kKmh, 1e-12);
  EXPECT_NEAR(t.lat_at(0.5), 0.0, 1e-12);
}

struct Case {
  const char* name;
  bool haversine;
  bool lateral;
  std::size_t samples;
};

class EventThreshold : public ::testing::TestWithParam<Case> {};

// 8 km/h within 150 ms: a 150 ms rectangle or haversine of exactly 8 km/h is an event, +1 % is, -1 %
// is not; on either axis.
TEST_P(EventThreshold, AtAboveBelow) {
  const Case c = GetParam();
  for (const double f : {1.0, 1.01, 0.99}) {
    Record r(200);
    auto& a = c.lateral ? r.lat : r.lon;
    if (c.haversine) r.haversine(a, 50, c.samples, -8.0 * kKmh * f);
    else r.rect(a, 50, c.samples, -8.0 * kKmh * f);
    const auto ev = find_events(r.track());
    SCOPED_TRACE(f);
    ASSERT_EQ(ev.size(), f >= 1.0 ? 1u : 0u);
    if (!ev.empty()) {
      EXPECT_EQ(ev[0].lateral, c.lateral);
      EXPECT_EQ(ev[0].longitudinal, !c.lateral);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Pulses, EventThreshold,
                         ::testing::Values(Case{"rect_long_150ms", false, false, 15},
                                           Case{"rect_lat_150ms", false, true, 15},
                                           Case{"haversine_long_150ms", true, false, 15},
                                           Case{"haversine_lat_150ms", true, true, 15}),
                         [](const auto& i) { return std::string(i.param.name); });

// A 300 ms rectangle of 16 km/h holds 8 km/h in each 150 ms: event; 15.84 km/h (-1 %) is not.
TEST(Part563, WindowIs150ms) {
  for (const double f : {1.0, 0.99}) {
    Record r(200);
    r.rect(r.lon, 50, 30, 16.0 * kKmh * f);
    EXPECT_EQ(find_events(r.track()).size(), f >= 1.0 ? 1u : 0u);
  }
}

// Time zero: first point of the first 20 ms interval with a cumulative delta-V over 0.8 km/h.
// A 20 ms precursor of exactly 0.8 km/h, 20 ms before the main pulse, is not "over": time zero stays
// at the main pulse; at +1 % it moves to the precursor.
TEST(Part563, TimeZeroLongitudinalThreshold) {
  for (const double f : {0.99, 1.0, 1.01}) {
    Record r(200);
    r.rect(r.lon, 46, 2, -0.8 * kKmh * f);  // [0.455, 0.475)
    r.rect(r.lon, 50, 15, -9.0 * kKmh);     // [0.495, 0.645), 16.7 m/s^2
    const auto ev = find_events(r.track());
    ASSERT_EQ(ev.size(), 1u);
    SCOPED_TRACE(f);
    EXPECT_EQ(ev[0].time_zero_axis, "longitudinal");
    if (f > 1.0) {
      EXPECT_NEAR(ev[0].time_zero_s, 0.455, 0.0011);
    } else {
      // Window [t, t + 0.02] holds (t + 0.02 - 0.495) * 16.67 m/s^2 > 0.8 km/h from t = 0.4883.
      EXPECT_NEAR(ev[0].time_zero_s, 0.495 - 0.02 + (0.8 * kKmh) / (9.0 * kKmh / 0.15), 0.0011);
    }
  }
}

// Lateral time zero uses a 5 ms interval: a 10 ms lateral sample of 0.8 km/h holds 0.4 km/h in any
// 5 ms (not over); a 10 ms sample of 1.6 km/h holds exactly 0.8 (not over), +1 % is over.
TEST(Part563, TimeZeroLateralFiveMs) {
  for (const double f : {0.99, 1.0, 1.01}) {
    Record r(200);
    r.rect(r.lat, 46, 1, 1.6 * kKmh * f);  // [0.455, 0.465)
    r.rect(r.lat, 50, 15, 30.0 * kKmh);    // 55.6 m/s^2: 1.0 km/h per 5 ms
    r.rect(r.lon, 50, 15, -1.0 * kKmh);    // longitudinal below its time-zero level
    const auto ev = find_events(r.track());
    ASSERT_EQ(ev.size(), 1u);
    SCOPED_TRACE(f);
    if (f > 1.0) {
      EXPECT_EQ(ev[0].time_zero_axis, "lateral");
      EXPECT_NEAR(ev[0].time_zero_s, 0.455, 0.0011);
    } else {
      EXPECT_GT(ev[0].time_zero_s, 0.47);
    }
  }
}

// End of event: the resultant delta-V within 20 ms at or below 0.8 km/h. A tail of exactly
// 0.8 km/h per 20 ms counts as the end (at the threshold); +1 % keeps the event going to the tail's
// end; -1 % ends it too.
TEST(Part563, EndOfEventThreshold) {
  for (const double f : {0.99, 1.0, 1.01}) {
    Record r(300);
    r.rect(r.lon, 50, 15, -9.0 * kKmh);              // [0.495, 0.645)
    r.rect(r.lon, 65, 10, -4.0 * kKmh * f);          // tail [0.645, 0.745): 0.8 km/h per 20 ms
    const auto ev = find_events(r.track());
    ASSERT_EQ(ev.size(), 1u);
    SCOPED_TRACE(f);
    ASSERT_TRUE(ev[0].end_found);
    if (f > 1.0) EXPECT_NEAR(ev[0].end_s, 0.745 + 0.02 * (1.0 - 1.0 / 1.01), 0.0011);
    else EXPECT_NEAR(ev[0].end_s, 0.665, 0.0011);
  }
}

// Several events in one record, each found after the previous end; resultant end uses both axes.
TEST(Part563, SeveralEvents) {
  Record r(400);
  r.haversine(r.lon, 50, 10, -20.0 * kKmh);
  r.haversine(r.lat, 200, 8, 12.0 * kKmh);
  r.rect(r.lon, 320, 15, 7.9 * kKmh);  // below: no third event
  const auto ev = find_events(r.track());
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_TRUE(ev[0].longitudinal);
  EXPECT_TRUE(ev[1].lateral);
  EXPECT_LT(ev[0].end_s, ev[1].time_zero_s);
  EXPECT_NEAR(ev[0].time_zero_s, 0.50, 0.02);
  EXPECT_NEAR(ev[1].time_zero_s, 2.00, 0.03);  // 5 ms lateral criterion: 2.021
}

TEST(Part563, ParamsValidate) {
  bbx::event::Part563Params p;
  EXPECT_TRUE(p.validate().empty());
  p.event_window_s = 0.0;
  EXPECT_FALSE(p.validate().empty());
  EXPECT_THROW((void)find_events(DeltaVTrack(), p), std::invalid_argument);
}

}  // namespace
