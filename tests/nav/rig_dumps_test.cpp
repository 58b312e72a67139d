// Acceptance 1 on the rig dumps of the navigation drives (testdata/rig/nav_*: firmware 2 on the
// simulated board, testdata/rig/README.md): the library on the parsed dump, the simulator's true
// calibration and mounting, scored against the scenario's truth at each sample's scenario time
// (rig clock from mpu_log.csv), after the dump's first 10 s. Nothing depends on the accel range
// (+-8 g or +-16 g recordings).
#include <algorithm>
#include <iostream>

#include <gtest/gtest.h>

#include <bbx/calib/imu_model.hpp>
#include <bbx/nav/gps_fix.hpp>
#include <bbx/nav/navigate.hpp>
#include <bbx/nav/wgs84.hpp>
#include <bbx/parse/dump.hpp>
#include <bbx/sim/scenario_json.hpp>
#include <bbx/sim/trajectory.hpp>

#include "acceptance.hpp"
#include "rig_clock.hpp"
#include "sim_drive.hpp"

namespace {

class RigDrives : public ::testing::TestWithParam<const char*> {};

TEST_P(RigDrives, AccuracyAgainstTruth) {
  const std::string dir = std::string(BBX_TESTDATA_DIR) + "/rig/" + GetParam();
  const auto scenario = bbx::sim::load_scenario_file(std::string(BBX_TESTDATA_DIR) + "/scenarios/" + GetParam() + ".json");
  const auto dump = bbx::parse::parse_dump_file(dir + "/dump.txt");
  ASSERT_GT(dump.imu.samples.size(), 2000u);
  const auto samples = bbx::calib::apply_calibration(navtest::true_calibration(scenario.errors), dump.imu.samples);
  const auto gps = bbx::nav::gps_fixes(dump.gps.records);
  const auto r = bbx::nav::navigate({samples, gps.fixes, scenario.body_from_mpu, std::nullopt, bbx::nav::imu_filter_delay(dump)}, navtest::sim_params());
  ASSERT_EQ(r.smoothed.size(), samples.size());
  // Matched in the middle of the drive: at rest consecutive raw samples can repeat.
  const auto offset = bbx_test::rig_clock_offset(dir + "/mpu_log.csv", dump.imu.samples, samples.size() / 2);
  ASSERT_TRUE(offset) << "dump samples not found in mpu_log.csv";
  const bbx::sim::Trajectory traj(scenario);
  std::vector<bbx::sim::TruthState> truth;
  truth.reserve(samples.size());
  for (const auto& s : samples) truth.push_back(traj.at(s.t_s + *offset));
  const auto m = navtest::compare(scenario, truth, r.smoothed, truth.front().t_s + 10.0);

  // The receiver's own error at its fixes, for the position bound (as in drives_test.cpp).
  const auto& g = scenario.gps;
  const bbx::nav::LocalFrame frame(g.origin_lat_deg, g.origin_lon_deg, g.origin_alt_m);
  double e2 = 0.0;
  std::size_t n = 0;
  for (const auto& f : gps.fixes) {
    if (!f.valid || !f.lat_deg || !f.lon_deg || f.t_fix_s < samples.front().t_s + 10.0) continue;
    const auto p = frame.ned_m(*f.lat_deg, *f.lon_deg, 0.0);
    e2 += (p - traj.at(f.t_fix_s + *offset).position_ned_m).head<2>().squaredNorm();
    ++n;
  }
  const double gps_rms = std::sqrt(e2 / static_cast<double>(std::max<std::size_t>(n, 1)));
  std::cout << GetParam() << " (rig, " << samples.size() << " samples, clock offset " << *offset << " s): "
            << navtest::describe("smoothed", m) << "; gps fixes alone " << gps_rms << " m rms\n";
  EXPECT_GE(n, 20u) << "too few valid fixes in the scored window";
  navtest::expect_acceptance_1(m, gps_rms);
}

INSTANTIATE_TEST_SUITE_P(Nav, RigDrives,
                         ::testing::Values("nav_launch_0_100", "nav_hard_braking", "nav_roundabout",
                                           "nav_hill_climb", "nav_gps_outage_turn"));

}  // namespace
