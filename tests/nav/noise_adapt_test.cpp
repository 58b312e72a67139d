// Measurement noise from the innovations (NavParams::noise_adapt_passes, docs/nav.md
// "Measurement noise from the innovations") against the simulator's known noise levels.
#include <cmath>
#include <iostream>
#include <numbers>

#include <gtest/gtest.h>

#include "sim_drive.hpp"

namespace {

const bbx::nav::MeasurementNoise& noise_of(const bbx::nav::NavResult& r, const std::string& name) {
  for (const auto& m : r.measurement_noise)
    if (m.name == name) return m;
  throw std::runtime_error("no measurement_noise entry " + name);
}

class NoiseAdapt : public ::testing::TestWithParam<const char*> {};

// The simulator's noises, derived from its parameters (not from the navigator):
// - magnetometer heading per block: white field noise noise_uT per sample and axis, averaged over a
//   block (one AK8963 sample per IMU sample in continuous mode 2), over the horizontal field F cos I;
// - GPS velocity: RMC speed noise speed_sigma_mps along the track; the course is exact but for its
//   0.01 deg steps (< 0.005 m/s across the track at 30 m/s), so the cross-track sigma must end at
//   its floor;
// - the non-holonomic constraint: the simulated car has no side slip or lever arm, so the lateral
//   and vertical body velocity is zero and the estimate must end at its floor.
TEST_P(NoiseAdapt, EstimatesTheSimulatorsNoises) {
  const auto d = navtest::simulate_drive(GetParam());
  ASSERT_EQ(d.scenario.sensor.mag_mode, 6) << "the reference assumes one magnetometer sample per IMU sample";
  auto params = navtest::sim_params();
  params.noise_adapt_passes = 3;
  const auto r = bbx::nav::navigate(navtest::nav_input(d), params);
  const auto& e = d.scenario.earth;
  const double horizontal_uT = e.field_total_uT * std::cos(e.inclination_deg * std::numbers::pi / 180.0);
  const double mag_ref_deg = d.sim.errors.mag.noise_uT / std::sqrt(static_cast<double>(params.block_samples)) /
                             horizontal_uT * 180.0 / std::numbers::pi;
  const double vel_ref_mps = d.scenario.gps.speed_sigma_mps;
  const auto& mag = noise_of(r, "mag_heading");
  const auto& vel = noise_of(r, "gps_velocity");
  const auto& cross = noise_of(r, "gps_velocity_cross_track");
  const auto& nhc = noise_of(r, "non_holonomic");
  std::cout << "passes " << r.noise_adapt_passes << ": mag " << mag.sigma << " deg (simulator " << mag_ref_deg
            << "), gps velocity " << vel.sigma << " m/s (simulator " << vel_ref_mps << "), cross-track " << cross.sigma << " m/s (" << cross.source << "), nhc " << nhc.sigma
            << " m/s (" << nhc.source << ")\n";
  EXPECT_EQ(mag.source, "innovations");
  EXPECT_NEAR(mag.sigma / mag_ref_deg, 1.0, 0.2);
  EXPECT_NEAR(mag.nis_per_dof, 1.0, 0.1);
  EXPECT_EQ(vel.source, "innovations");
  // Part of the speed noise is taken by the filter's own velocity covariance (S = H P H' + R).
  EXPECT_GE(vel.sigma / vel_ref_mps, 0.5);
  EXPECT_LE(vel.sigma / vel_ref_mps, 1.3);
  EXPECT_EQ(cross.source, "innovations, at the floor");
  EXPECT_EQ(nhc.source, "innovations, at the floor");
  EXPECT_DOUBLE_EQ(nhc.sigma, params.nhc_sigma_min_mps);
}

INSTANTIATE_TEST_SUITE_P(Nav, NoiseAdapt,
                         ::testing::Values("nav_launch_0_100", "nav_hard_braking", "nav_roundabout",
                                           "nav_hill_climb", "nav_gps_outage_turn"));

}  // namespace
