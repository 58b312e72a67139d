// Issue 11 acceptance on the rig dumps (the real firmware on the simulated board), against the
// scenario truth: sim.json (crash pulses, mounting) and mpu_log.csv (scenario time of every latched
// sample, which places the dump's t_s on the scenario clock). Tolerances, not exact values: the
// checks hold for a +-8 g and a +-16 g recording (a clipped event is checked by its interval).
#include <bbx/calib/calibration_file.hpp>
#include <bbx/calib/imu_model.hpp>
#include <bbx/event/analysis.hpp>
#include <bbx/event/nav_speed.hpp>
#include <bbx/event/capture.hpp>
#include <bbx/parse/dump.hpp>
#include <bbx/vehicle/mounting.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>

#include <gtest/gtest.h>

#include "rig_clock.hpp"
#include <nlohmann/json.hpp>

namespace {

struct Truth {
  double t0_s;
  double dv_kmh;
  double pdof_deg;
  std::string shape;
  double duration_s;
  double tz_s;  ///< Part 563 time zero of the true pulse (reference_time_zero)
};

/// Normalised cumulative pulse P(tau) (0..1) of the simulator's shapes (docs/scenarios.md).
double cumulative(const std::string& shape, double T, double tau) {
  const double pi = 3.14159265358979323846;
  const double x = std::clamp(tau, 0.0, T);
  if (shape == "haversine") return x / T - std::sin(2.0 * pi * x / T) / (2.0 * pi);
  return 0.5 * (1.0 - std::cos(pi * x / T));  // half_sine
}

/// Independent reference: Part 563.5 time zero of the true (continuous, unfiltered) pulse, on a
/// 0.1 ms grid: the first point of a 20 ms interval with a longitudinal delta-V over 0.8 km/h, or
/// of a 5 ms interval with a lateral one; if neither occurs, the 20 ms rule on the resultant (the
/// rule docs/bbx-event.md states).
double reference_time_zero(const Truth& t) {
  const double pi = 3.14159265358979323846;
  const double dv = t.dv_kmh / 3.6, c = std::abs(std::cos(t.pdof_deg * pi / 180.0)),
               s = std::abs(std::sin(t.pdof_deg * pi / 180.0)), thr = 0.8 / 3.6;
  auto dp = [&](double tau, double w) { return cumulative(t.shape, t.duration_s, tau + w) - cumulative(t.shape, t.duration_s, tau); };
  for (double tau = -0.03; tau < t.duration_s; tau += 1e-4)
    if (dv * c * dp(tau, 0.020) > thr || dv * s * dp(tau, 0.005) > thr) return t.t0_s + tau;
  for (double tau = -0.03; tau < t.duration_s; tau += 1e-4)
    if (dv * dp(tau, 0.020) > thr) return t.t0_s + tau;
  return t.t0_s;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class RigAcceptance : public ::testing::TestWithParam<const char*> {};

TEST_P(RigAcceptance, AgainstScenarioTruth) {
  const std::string dir = std::string(BBX_RIG_DIR) + "/" + GetParam();
  const auto dump = bbx::parse::parse_dump_file(dir + "/dump.txt");
  const auto calib = bbx::calib::read_calibration_text(slurp(BBX_EVENT_CALIB));
  const auto samples = bbx::calib::apply_calibration(calib, dump.imu.samples);
  const auto sim = nlohmann::json::parse(slurp(dir + "/sim.json"));
  Eigen::Matrix3d truth_mount;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) truth_mount(i, k) = sim["scenario"]["body_from_mpu"][static_cast<std::size_t>(i)][static_cast<std::size_t>(k)].get<double>();
  std::vector<Truth> truth;
  for (const auto& c : sim["crashes"])
  {
    truth.push_back({c["t0_s"].get<double>(), c["delta_v_kmh"].get<double>(), c["pdof_deg"].get<double>(),
                     c["shape"].get<std::string>(), c["duration_s"].get<double>(), 0.0});
    truth.back().tz_s = reference_time_zero(truth.back());
  }
  const auto offset = bbx_test::rig_clock_offset(dir + "/mpu_log.csv", dump.imu.samples);
  ASSERT_TRUE(offset.has_value()) << "dump not found in mpu_log.csv";

  const auto m = bbx::vehicle::estimate_mounting(samples, dump.gps.records);
  ASSERT_TRUE(m.valid) << (m.problems.empty() ? "" : m.problems.front());
  const double mount_err = bbx::vehicle::rotation_angle_deg(m.body_from_mpu, truth_mount);
  EXPECT_LT(mount_err, 1.0);
  const auto a = bbx::event::analyze(samples, dump.gps.records, bbx::event::capture_info(dump, "test"), m);

  std::size_t expected = 0;
  for (const Truth& t : truth) expected += t.dv_kmh >= 8.0 ? 1 : 0;
  ASSERT_EQ(a.events.size(), expected);
  std::printf("| %s | mounting %.2f deg (1-sigma %.2f) |\n", GetParam(), mount_err, m.uncertainty_deg);
  std::size_t n = 0;
  for (const Truth& t : truth) {
    if (t.dv_kmh < 8.0) continue;
    const auto& e = a.events[n++];
    const double tz_err_ms = (e.time_zero_s + *offset - t.tz_s) * 1000.0;
    const double pdof_err = std::remainder(e.pdof_deg - t.pdof_deg, 360.0);
    EXPECT_LE(std::abs(tz_err_ms), 10.0);
    EXPECT_LE(std::abs(pdof_err), 5.0);
    if (e.clip.clipped) {
      EXPECT_LE(e.dv_resultant_bounds_kmh.lo, t.dv_kmh);
      EXPECT_GE(e.dv_resultant_bounds_kmh.hi, t.dv_kmh);
    } else {
      EXPECT_LE(std::abs(e.dv_resultant_max_kmh - t.dv_kmh), 0.05 * t.dv_kmh);
    }
    std::printf("|   event %d | time zero %+.1f ms (pulse onset %+.0f ms) | PDOF %+.1f (truth %+.0f) | dV %.2f km/h (truth %.1f, %+.1f %%) | "
                "clipped %s [%.1f, %.1f] width %.1f |\n", e.number, tz_err_ms, (t.tz_s - t.t0_s) * 1000.0, e.pdof_deg, t.pdof_deg,
                e.dv_resultant_max_kmh, t.dv_kmh, 100.0 * (e.dv_resultant_max_kmh / t.dv_kmh - 1.0),
                e.clip.clipped ? "yes" : "no", e.dv_resultant_bounds_kmh.lo, e.dv_resultant_bounds_kmh.hi,
                e.dv_resultant_bounds_kmh.hi - e.dv_resultant_bounds_kmh.lo);
  }
}

// Speed at time zero from both sources (GPS; libs/nav through bbx/event/nav_speed.hpp) against the
// scenario: the end speed of the drive segment just before the first crash segment.
TEST_P(RigAcceptance, SpeedAtTimeZeroBothSources) {
  const std::string dir = std::string(BBX_RIG_DIR) + "/" + GetParam();
  const auto sim = nlohmann::json::parse(slurp(dir + "/sim.json"));
  std::optional<double> truth_kmh;
  for (const auto& seg : sim["scenario"]["segments"]) {
    if (seg["type"] == "crash") break;
    truth_kmh = seg.contains("speed_end_kmh") ? std::optional<double>(seg["speed_end_kmh"].get<double>()) : std::nullopt;
  }
  if (!truth_kmh || *truth_kmh < 5.0) GTEST_SKIP() << "no steady drive before the first crash";
  const auto dump = bbx::parse::parse_dump_file(dir + "/dump.txt");
  const auto calib = bbx::calib::read_calibration_text(slurp(BBX_EVENT_CALIB));
  const auto samples = bbx::calib::apply_calibration(calib, dump.imu.samples);
  const auto m = bbx::vehicle::estimate_mounting(samples, dump.gps.records);
  ASSERT_TRUE(m.valid);
  const auto info = bbx::event::capture_info(dump, "test");
  const auto gps = bbx::event::analyze(samples, dump.gps.records, info, m);
  const auto nav = bbx::event::navigated_speed(samples, dump, m);
  ASSERT_TRUE(nav.problem.empty()) << nav.problem;
  const auto fused = bbx::event::analyze(samples, dump.gps.records, info, m, {}, nav.series);
  if (gps.events.empty()) GTEST_SKIP() << "no Part 563 event";
  ASSERT_EQ(fused.events.size(), gps.events.size());
  EXPECT_EQ(fused.speed_source, "GPS-aided inertial (RTS smoothed)");
  for (const auto* a : {&gps, &fused}) {
    const auto& e = a->events.front();
    ASSERT_TRUE(e.speed_at_time_zero_kmh && e.speed_at_time_zero_sigma_kmh);
    const double err = *e.speed_at_time_zero_kmh - *truth_kmh;
    std::printf("| %s | %s | speed at time zero %.2f +- %.2f km/h (truth %.1f, %+.2f) |\n", GetParam(),
                a->speed_source.c_str(), *e.speed_at_time_zero_kmh, *e.speed_at_time_zero_sigma_kmh, *truth_kmh, err);
    EXPECT_GT(*e.speed_at_time_zero_sigma_kmh, 0.0);
    // Issue 12: the navigated speed (bbx-event's default) within 0.5 km/h of the truth; the 1 Hz
    // GPS speed, the fallback, within 1 km/h.
    EXPECT_LE(std::abs(err), a == &gps ? 1.0 : 0.5);
  }
}

INSTANTIATE_TEST_SUITE_P(Crashes, RigAcceptance,
                         ::testing::Values("city_drive_frontal_crash", "side_impact", "rollover", "rear_impact_stopped",
                                           "oblique_impact", "two_events", "bump_below_threshold", "unusual_mounting"),
                         [](const auto& i) { return std::string(i.param); });

}  // namespace
