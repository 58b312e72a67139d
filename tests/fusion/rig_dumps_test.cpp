// Issue 13, acceptance 2 (rig part): on the bundled rig dumps (the real firmware on the simulated
// board, testdata/rig/), bbx's heading and tilt against the scenario's truth (libs/sim
// trajectory, testdata/scenarios/) are at least as good as Madgwick MARG's. The dump's time axis
// is tied to scenario time through its first sample's raw registers in mpu_log.csv. Nothing
// depends on the accelerometer range (+-8 g or +-16 g recordings) or on exact values: the
// comparison is between the two filters on the same samples, with a small tolerance.
#include <iostream>

#include <gtest/gtest.h>

#include <bbx/parse/dump.hpp>
#include <bbx/sim/trajectory.hpp>

#include "rig_clock.hpp"
#include "sim_truth.hpp"

namespace {

using namespace bbx_test;
using bbx::fusion::FilterKind;

struct Scores {
  double heading_deg = 0.0, tilt_deg = 0.0;
};

class RigDumps : public ::testing::TestWithParam<const char*> {};

TEST_P(RigDumps, HeadingAndTiltAtLeastAsGoodAsMadgwickMarg) {
  const std::string name = GetParam();
  const std::string dir = std::string(BBX_TESTDATA_DIR) + "/rig/" + name;
  const auto scenario =
      bbx::sim::load_scenario_file(std::string(BBX_TESTDATA_DIR) + "/scenarios/" + name + ".json");
  const auto dump = bbx::parse::parse_dump_file(dir + "/dump.txt");
  ASSERT_GT(dump.imu.samples.size(), 1000u) << "dump too short to score";
  // The simulator's true errors (the scenarios use the defaults) undone.
  const auto samples = bbx::calib::apply_calibration(true_calibration(scenario.errors), dump.imu.samples);

  // Dump time -> scenario time, checked at both ends (a gap in the dump would show here).
  const auto offset_first = bbx_test::rig_clock_offset(dir + "/mpu_log.csv", dump.imu.samples);
  const auto offset_last =
      bbx_test::rig_clock_offset(dir + "/mpu_log.csv", dump.imu.samples, dump.imu.samples.size() - 4);
  ASSERT_TRUE(offset_first && offset_last);
  const double offset_s = *offset_first;
  ASSERT_NEAR(*offset_last, offset_s, 0.011) << "dump and scenario time disagree";
  const bbx::sim::Trajectory traj(scenario);
  std::vector<Eigen::Quaterniond> truth;
  std::vector<double> t_s;
  std::vector<bool> rest;
  for (const auto& s : samples) {
    const auto state = traj.at(s.t_s + offset_s);
    truth.push_back(state.ned_from_mpu);
    t_s.push_back(s.t_s);
    rest.push_back(state.gyro_in_mpu_rads.norm() < 1e-9);
  }

  // Both filters from the identity, scored after 15 s (as the thesis's simulations). Tilt is
  // the inclination error (angle between the verticals): the dumps include a rollover.
  const auto score = [&](FilterKind filter) {
    bbx::fusion::FuseParams p;
    p.mode = bbx::fusion::FusionMode::marg;
    p.init = bbx::fusion::InitMode::identity;
    p.filter = filter;
    p.alignment = bbx::fusion::Alignment::seed();
    const Errors err = orientation_errors(bbx::fusion::fuse(samples, p), truth, t_s, rest,
                                          scenario.earth.declination_deg);
    const auto keep = window(err, t_s.front() + 15.0, t_s.back() + 1.0, false);
    return Scores{rms(err.heading_deg, keep), rms(err.inclination_deg, keep)};
  };
  const Scores mad = score(FilterKind::madgwick), own = score(FilterKind::bbx);
  std::cout << name << " (" << samples.size() << " samples): heading RMS Madgwick " << mad.heading_deg
            << " deg, bbx " << own.heading_deg << " deg; tilt RMS Madgwick " << mad.tilt_deg
            << " deg, bbx " << own.tilt_deg << " deg\n";
  // "At least as good", with 2 % + 0.01 deg of slack so that a regeneration of the dumps (new
  // noise draws, another accelerometer range) does not flip a tie.
  const double heading_bound = 1.02 * mad.heading_deg + 0.01, tilt_bound = 1.02 * mad.tilt_deg + 0.01;
  EXPECT_LE(own.heading_deg, heading_bound);
  EXPECT_LE(own.tilt_deg, tilt_bound);
}

INSTANTIATE_TEST_SUITE_P(Issue13, RigDumps,
                         ::testing::Values("simulation_1", "simulation_2", "city_drive_frontal_crash",
                                           "side_impact", "rollover", "oblique_impact",
                                           "rear_impact_stopped", "bump_below_threshold",
                                           "two_events", "unusual_mounting", "nav_roundabout",
                                           "nav_hill_climb", "nav_launch_0_100", "nav_hard_braking",
                                           "nav_gps_outage_turn"),
                         [](const auto& param_info) { return std::string(param_info.param); });

}  // namespace
