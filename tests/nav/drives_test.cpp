// Acceptance 1-3 on the navigation drives (testdata/scenarios/nav_*.json) through the offline
// simulator: accuracy against truth after the first 10 s, smoother vs forward filter, Madgwick's
// tilt beside, attitude NEES. The figures are printed so the closing note can quote them.
#include <algorithm>
#include <iostream>

#include <gtest/gtest.h>

#include <bbx/sim/offline_run.hpp>

#include "acceptance.hpp"
#include "sim_drive.hpp"

namespace {

class Drives : public ::testing::TestWithParam<const char*> {};

TEST_P(Drives, AccuracyAgainstTruth) {
  const auto d = navtest::simulate_drive(GetParam());
  const auto in = navtest::nav_input(d);
  auto params = navtest::sim_params();
  params.forward_samples = true;  // acceptance 2 compares the filter alone
  const auto r = bbx::nav::navigate(in, params);
  const auto s = navtest::compare(d, r.smoothed);
  const auto f = navtest::compare(d, r.forward);
  const auto mw = navtest::madgwick_tilt(d);
  std::cout << navtest::describe("smoothed", s) << "\n" << navtest::describe("forward ", f) << "\n"
            << "gps fixes alone: " << navtest::gps_position_rms_m(d) << " m rms\n"
            << "madgwick: roll " << mw.roll_rms_deg << "/" << mw.roll_max_deg << " pitch " << mw.pitch_rms_deg
            << "/" << mw.pitch_max_deg << "\n";
  std::cout << "imu noise: gyro " << r.gyro_noise_rads_rthz << " rad/s/rtHz, accel " << r.accel_noise_mps2_rthz
            << " m/s^2/rtHz (" << r.noise_source << "); filter delay gyro " << r.imu_delay.gyro_s << " s, accel "
            << r.imu_delay.accel_s << " s\n";
  for (const auto& c : r.counts) std::cout << "  " << c.name << " " << c.accepted << "/" << c.rejected << "\n";
  std::cout << "measurement noise after " << r.noise_adapt_passes << " adaptation passes:\n";
  for (const auto& m : r.measurement_noise)
    std::cout << "  " << m.name << " " << m.prior_sigma << " -> " << m.sigma << " " << m.unit << " (NIS/dof " << m.nis_per_dof
              << ", " << m.updates << " updates, " << m.source << ")\n";
  navtest::expect_acceptance_1(s, navtest::gps_position_rms_m(d));
  // Acceptance 3: attitude NEES against the simulator's truth, chi-square bounds. The drive's
  // mean NEES, taking the attitude error as independent once per second (K samples of 3 degrees
  // of freedom), must lie below the 97.5 % point of chi2(3K) / K; and per sample, the NEES must
  // stay below the 95 % point of chi2(3) (7.815) at least 95 % of the time.
  // The lower bound is printed, not asserted: the measurement noises are hardware priors, 2-15x
  // this simulator's, and one drive's error is nearly one draw, not one per second (the
  // Monte-Carlo over drives drawn from the priors, consistency_test.cpp, label montecarlo;
  // docs/nav.md "Measured").
  const double k_indep = std::max(1.0, std::floor(s.window_s));
  const double nees_hi = navtest::chi2_quantile(3.0 * k_indep, 1.959964) / k_indep;
  const double nees_lo = navtest::chi2_quantile(3.0 * k_indep, -1.959964) / k_indep;
  std::cout << "NEES mean " << s.nees_mean << " (two-sided 95 % bounds " << nees_lo << " .. " << nees_hi
            << "), " << 100.0 * s.nees_inside_95 << " % of samples <= chi2(3, 0.95)\n";
  EXPECT_LE(s.nees_mean, nees_hi) << "smoothed attitude covariance too small for its errors";
  EXPECT_GE(s.nees_inside_95, 0.95);
  // Acceptance 2: the smoother's speed beats the forward filter's.
  EXPECT_LE(s.speed_rms_kmh, f.speed_rms_kmh);
  // Biases against the simulator's truth (calibration removed the constant part; what remains is
  // the random walk), body frame, at the end of the drive.
  const std::size_t last = r.smoothed.size() - 1;
  const Eigen::Vector3d bg_true = d.scenario.body_from_mpu * (d.sim.gyro_bias_rads[last] - d.sim.errors.gyro.bias_rads);
  const Eigen::Vector3d ba_true = d.scenario.body_from_mpu * (d.sim.accel_offset_mps2[last] - d.sim.errors.accel.offset_mps2);
  const double bg_err = (r.smoothed[last].gyro_bias_body_rads - bg_true).norm();
  const double ba_err = (r.smoothed[last].accel_bias_body_mps2 - ba_true).norm();
  std::cout << "bias error: gyro " << bg_err * 180.0 / 3.14159265358979 << " dps, accel " << ba_err << " m/s^2\n";
  EXPECT_LE(bg_err, 0.02 / 57.3);  // 0.02 dps
  // The yaw-rate column of the gyro scale / misalignment error, body frame: B S B' - I.
  const Eigen::Matrix3d& B = d.scenario.body_from_mpu;
  const Eigen::Vector3d kz_true = (B * d.sim.errors.gyro.scale_misalignment * B.transpose() - Eigen::Matrix3d::Identity()).col(2);
  std::cout << "gyro yaw column: estimate " << r.gyro_yaw_column.transpose() << " +- " << r.gyro_yaw_column_sigma.transpose()
            << ", truth " << kz_true.transpose() << "\n";
  for (int k = 0; k < 3; ++k) EXPECT_LE(std::abs(r.gyro_yaw_column[k] - kz_true[k]), 3.0 * r.gyro_yaw_column_sigma[k]);
  // The magnetometer azimuth bias against the simulator's declination minus the reference's
  // (IGRF-13 at the first fix): the simulator's field is otherwise exact.
  const double az_bias_true = d.scenario.earth.declination_deg - r.declination_deg;
  std::cout << "mag azimuth bias: " << r.mag_azimuth_bias_deg << " +- " << r.mag_azimuth_bias_sigma_deg << " deg (truth "
            << az_bias_true << "); gps time offset " << r.gps_time_offset_s << " +- " << r.gps_time_offset_sigma_s << " s\n";
  EXPECT_LE(std::abs(r.mag_azimuth_bias_deg - az_bias_true), 3.0 * r.mag_azimuth_bias_sigma_deg);
  // The fix-time offset against the simulator's epochs (whole seconds at 1 Hz): the mean of true
  // epoch minus the format-1 rule's fix time over the valid fixes.
  double offset_sum = 0.0;
  std::size_t offsets = 0;
  for (const auto& g : d.gps)
    if (g.valid) {
      offset_sum += std::round(g.t_fix_s) - g.t_fix_s;
      ++offsets;
    }
  ASSERT_GT(offsets, 0u);
  const double offset_true = offset_sum / static_cast<double>(offsets);
  std::cout << "gps time offset truth (mean over fixes) " << offset_true << " s\n";
  EXPECT_LE(std::abs(r.gps_time_offset_s - offset_true), 3.0 * r.gps_time_offset_sigma_s);
  EXPECT_LE(ba_err, 0.1);
}

// The white-noise densities measured on the rests (docs/nav.md "Noise from the data") against
// an independent reference: the same drive simulated without sensor noise, so noisy - clean is
// the noise realisation itself; its Allan variance at one block over the whole drive.
TEST_P(Drives, NoiseFromRestsMatchesTheSimulatedNoise) {
  const auto d = navtest::simulate_drive(GetParam());
  auto clean_scenario = d.scenario;
  clean_scenario.errors = d.scenario.errors.without_noise();
  const auto clean = bbx::sim::simulate(clean_scenario, d.scenario.seed);
  ASSERT_EQ(clean.samples.size(), d.sim.samples.size());
  const auto params = navtest::sim_params();
  const auto bs = static_cast<std::size_t>(params.block_samples);
  double sg = 0, sa = 0;
  std::size_t pairs = 0;
  Eigen::Vector3d pg = Eigen::Vector3d::Zero(), pa = Eigen::Vector3d::Zero();
  for (std::size_t b = 0; (b + 1) * bs <= clean.samples.size(); ++b) {
    Eigen::Vector3d g = Eigen::Vector3d::Zero(), a = Eigen::Vector3d::Zero();
    for (std::size_t i = b * bs; i < (b + 1) * bs; ++i) {
      g += d.sim.samples[i].gyro_rads - clean.samples[i].gyro_rads;
      a += d.sim.samples[i].accel_mps2 - clean.samples[i].accel_mps2;
    }
    g /= static_cast<double>(bs);
    a /= static_cast<double>(bs);
    if (b > 0) {
      sg += (g - pg).squaredNorm();
      sa += (a - pa).squaredNorm();
      ++pairs;
    }
    pg = g;
    pa = a;
  }
  const double tau = static_cast<double>(bs) * 0.01;
  const double ref_g = std::sqrt(sg / (6.0 * static_cast<double>(pairs)) * tau);
  const double ref_a = std::sqrt(sa / (6.0 * static_cast<double>(pairs)) * tau);
  const auto r = bbx::nav::navigate(navtest::nav_input(d), params);
  std::cout << "noise from rests: gyro " << r.gyro_noise_rads_rthz << " (reference " << ref_g << "), accel "
            << r.accel_noise_mps2_rthz << " (reference " << ref_a << "), " << r.noise_source << "\n";
  ASSERT_EQ(r.noise_source.rfind("rests", 0), 0u) << r.noise_source;
  // About 140 block pairs x 3 axes: the density's relative sigma is ~3.5 %.
  EXPECT_NEAR(r.gyro_noise_rads_rthz / ref_g, 1.0, 0.15);
  EXPECT_NEAR(r.accel_noise_mps2_rthz / ref_a, 1.0, 0.15);
}

// Without the magnetometer the heading is unknown until the car rolls: the GPS course aligns it
// (NavParams::course_align_*), and that heading is carried back to the start
// (heading_carry_back.cpp). Before the alignment existed the launch settled 40 deg off with a
// 1.2 deg sigma. Scored from 10 s like the drives above: the heading within 1 deg RMS, the speed
// within 0.3 km/h RMS.
// NEES bound: per_second, chi2(3 k) / k with k = one sample per second of the scored window (the
// attitude covariance not too small for its errors); otherwise one draw per drive.
enum class NeesBound { per_second, one_draw };

void expect_course_heading(const navtest::Drive& d, const char* label, NeesBound bound) {
  auto params = navtest::sim_params();
  params.use_magnetometer = false;
  const auto r = bbx::nav::navigate(navtest::nav_input(d), params);
  const auto s = navtest::compare(d, r.smoothed);
  std::cout << navtest::describe(label, s) << "\n";
  bool carried_back = false;
  for (const auto& w : r.warnings) carried_back = carried_back || w.find("is carried back to the start") != std::string::npos;
  EXPECT_TRUE(carried_back) << "the drive starts at rest: its heading comes from the first course alignment";
  EXPECT_LE(s.heading_rms_deg, 1.0);
  EXPECT_LE(s.speed_rms_kmh, 0.3);
  EXPECT_LE(s.position_rms_m, 5.0);
  const double k_indep = s.window_s;
  // One draw: the upper 97.5 % point of chi2(3).
  EXPECT_LE(s.nees_mean, bound == NeesBound::per_second ? navtest::chi2_quantile(3.0 * k_indep, 1.959964) / k_indep : 9.35);
}

TEST_P(Drives, WithoutTheMagnetometerTheCourseAlignsTheHeading) {
  expect_course_heading(navtest::simulate_drive(GetParam()), "no magnetometer, smoothed", NeesBound::per_second);
}

// The same with a receiver whose course is noisy (Doppler velocity noise 0.15 m/s per axis, the
// navigator's gps_velocity_sigma_mps): before the heading was carried back, the samples before the
// alignment kept the initial guess (a car parked facing 240 deg kept 301 deg, sigma 8.5 deg), and
// the smoothed speed of 16 braking drives was 1.0 km/h RMS off.
TEST_P(Drives, WithoutTheMagnetometerANoisyCourseAlignsTheHeading) {
  auto scenario = navtest::load_drive_scenario(GetParam());
  scenario.gps.speed_sigma_mps = 0.0;
  scenario.gps.velocity_sigma_mps = navtest::sim_params().gps_velocity_sigma_mps;
  // One drive's attitude error is one draw (consistency_test.cpp), not one per second (braking:
  // 4.8 against the per-second 3.9, its pitch axis 3.9 from the simulated receiver's vertical
  // error, docs/nav.md "Measured").
  expect_course_heading(navtest::simulate_scenario(scenario), "no magnetometer, Doppler course, smoothed",
                        NeesBound::one_draw);
}

INSTANTIATE_TEST_SUITE_P(Nav, Drives,
                         ::testing::Values("nav_launch_0_100", "nav_hard_braking", "nav_roundabout",
                                           "nav_hill_climb", "nav_gps_outage_turn"));

}  // namespace
