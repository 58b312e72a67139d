// Acceptance 3: the attitude NEES over a Monte-Carlo of drives whose random parts follow the
// navigator's model (prior_draw.hpp): the random constants drawn from its priors, the receiver's
// and the magnetometer's noise as its noise model says; the default parameters but for the two
// noises the simulator cannot draw (the constraint's and the GPS white part, set to the truth's).
//
// One drive's attitude error is one draw, not one per second: it is dominated by the tilt /
// accelerometer-bias combination and the heading / declination error, which stay for the whole
// drive. So the consistency figure is the mean over S drives of each drive's time-averaged NEES,
// and its two-sided 95 % bounds are those of chi2(3 S) / S (Bar-Shalom, Li & Kirubarajan 2001,
// sec. 5.4.2, average NEES over independent runs).
#include <iostream>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "prior_draw.hpp"

namespace {

constexpr int kSeeds = 16;
constexpr std::uint64_t kFirstSeed = 1000;

class Consistency : public ::testing::TestWithParam<const char*> {};

TEST_P(Consistency, AttitudeNeesOverDrawnDrives) {
  const double hi = navtest::chi2_quantile(3.0 * kSeeds, 1.959964) / kSeeds;
  const double lo = navtest::chi2_quantile(3.0 * kSeeds, -1.959964) / kSeeds;
  double nees = 0.0, axes[3] = {0.0, 0.0, 0.0}, run_min = 1e300, run_max = 0.0;
  for (int k = 0; k < kSeeds; ++k) {
    const auto drawn = navtest::simulate_drive_from_priors(GetParam(), kFirstSeed + static_cast<std::uint64_t>(k),
                                                           navtest::sim_params());
    const auto m = navtest::compare(drawn.drive, bbx::nav::navigate(navtest::nav_input(drawn.drive), drawn.params).smoothed);
    nees += m.nees_mean;
    for (int a = 0; a < 3; ++a) axes[a] += m.nees_axis[a];
    run_min = std::min(run_min, m.nees_mean);
    run_max = std::max(run_max, m.nees_mean);
  }
  nees /= kSeeds;
  std::cout << fmt::format("{}: attitude NEES mean of {} drives {:.2f} (two-sided 95 % bounds {:.2f} .. {:.2f}; "
                           "drives {:.2f} .. {:.2f}); per body axis {:.2f} {:.2f} {:.2f} (1 each)\n",
                           GetParam(), kSeeds, nees, lo, hi, run_min, run_max, axes[0] / kSeeds, axes[1] / kSeeds,
                           axes[2] / kSeeds);
  EXPECT_LE(nees, hi) << "the attitude sigmas understate the errors";
  EXPECT_GE(nees, lo) << "the attitude sigmas overstate the errors";
}

INSTANTIATE_TEST_SUITE_P(NavSlow, Consistency,
                         ::testing::Values("nav_launch_0_100", "nav_hard_braking", "nav_roundabout",
                                           "nav_hill_climb", "nav_gps_outage_turn"));

}  // namespace
