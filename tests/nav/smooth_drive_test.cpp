// Drives without vibration (a smooth car, a damped mount): to the IMU's |f| and gyro alone a steady
// launch, a steady braking or a steady climb looks like rest. The rest test must see the
// horizontal specific force (NavParams::rest_max_horizontal_accel_mps2) and ask the GPS
// (rest_max_speed_mps), and a filter that went wrong anyway must come back
// (gps_reset_rejections) and say so. Before these, the launch ended 60 km/h RMS off with a 2.4 m
// position sigma against a 300 m error.
#include <cstdio>

#include <gtest/gtest.h>

#include "sim_drive.hpp"

namespace {

std::size_t count_of(const bbx::nav::NavResult& r, const std::string& name) {
  for (const auto& c : r.counts)
    if (c.name == name) return c.accepted;
  throw std::runtime_error("no count " + name);
}

navtest::Drive without_vibration(const char* name) {
  auto scenario = navtest::load_drive_scenario(name);
  scenario.vibration.clear();
  return navtest::simulate_scenario(scenario);
}

// Navigated with the defaults: no reset was needed and the drive is tracked.
void expect_tracked(const navtest::Drive& d) {
  const auto r = bbx::nav::navigate(navtest::nav_input(d), navtest::sim_params());
  const auto m = navtest::compare(d, r.smoothed);
  std::printf("%s\n", navtest::describe("smoothed", m).c_str());
  EXPECT_EQ(count_of(r, "gps_divergence_reset"), 0u);
  EXPECT_LE(m.speed_rms_kmh, 1.0);
  EXPECT_LE(m.speed_max_kmh, 2.0);
  EXPECT_LE(m.position_rms_m, 3.0);
  EXPECT_LE(m.roll_rms_deg, 1.0);
  EXPECT_LE(m.pitch_rms_deg, 1.0);
  EXPECT_LE(m.heading_rms_deg, 1.0);
}

class SmoothDrive : public ::testing::TestWithParam<const char*> {};

TEST_P(SmoothDrive, IsNotTakenForRest) { expect_tracked(without_vibration(GetParam())); }

INSTANTIATE_TEST_SUITE_P(Nav, SmoothDrive, ::testing::Values("nav_launch_0_100", "nav_hard_braking", "nav_hill_climb"));

// No GPS from 7 to 20 s, while the car leaves rest smoothly: no fix can veto the rest; the
// horizontal specific force must.
navtest::Drive smooth_launch_in_gps_loss() {
  auto d = without_vibration("nav_launch_0_100");
  for (auto& f : d.gps)
    if (f.t_fix_s > 7.0 && f.t_fix_s < 20.0) f.valid = false;
  return d;
}

TEST(NavSmoothLaunch, TheHorizontalForceVetoesRestInAGpsLoss) { expect_tracked(smooth_launch_in_gps_loss()); }

// The same drive with the rest taken from |f| and the gyro alone (the horizontal allowance at
// its maximum): the speed is held at zero through the launch and when the fixes come back every
// one fails the gate. The divergence reset must bring the filter back and say so.
TEST(NavSmoothLaunch, DivergenceResetRecoversAndIsReported) {
  const auto d = smooth_launch_in_gps_loss();
  auto params = navtest::sim_params();
  params.rest_max_horizontal_accel_mps2 = 10.0;
  const auto with_reset = bbx::nav::navigate(navtest::nav_input(d), params);
  params.gps_reset_rejections = 0;
  const auto without_reset = bbx::nav::navigate(navtest::nav_input(d), params);
  const auto on = navtest::compare(d, with_reset.smoothed, 25.0);
  const auto off = navtest::compare(d, without_reset.smoothed, 25.0);
  std::printf("after 25 s, with the reset: %s\nwithout: %s\n", navtest::describe("smoothed", on).c_str(),
              navtest::describe("smoothed", off).c_str());
  EXPECT_GT(off.speed_rms_kmh, 20.0) << "the drive no longer diverges: the test tests nothing";
  EXPECT_GE(count_of(with_reset, "gps_divergence_reset"), 1u);
  EXPECT_LE(on.speed_rms_kmh, 5.0);
  EXPECT_LE(on.position_rms_m, 10.0);
  bool warned = false;
  for (const auto& w : with_reset.warnings) warned = warned || w.find("diverged and was reset") != std::string::npos;
  EXPECT_TRUE(warned);
}

}  // namespace
