// Acceptance 3: the bundled thesis Simulation 1 and 2 scenarios (libs/sim, testdata/scenarios),
// calibrated with the simulator's true device errors (bbx::calib::ImuModel, as bbx-fuse does),
// aligned with the thesis mapping (seed) and fused. Known truth: ned_from_mpu per sample.
//  - MARG heading within 2 deg RMS of truth after 15 s; roll/pitch within 1 deg RMS at rest.
//  - Simulation 2, IMU only: the yaw error grows after each rotation burst; MARG's does not.
// The gyro's scale/cross-axis errors are not part of the calibration model (bias only), which is
// what makes the IMU-only yaw drift during the bursts, as in the thesis.
#include <cmath>
#include <iostream>
#include <numeric>

#include <gtest/gtest.h>

#include <bbx/calib/imu_model.hpp>
#include <bbx/fusion/fuse.hpp>
#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>
#include <bbx/sim/scenario_json.hpp>
#include <bbx/sim/simulate.hpp>

namespace {

constexpr double deg = 180.0 / 3.14159265358979323846;

double wrap_deg(double a) {
  while (a > 180.0) a -= 360.0;
  while (a <= -180.0) a += 360.0;
  return a;
}

struct Errors {
  std::vector<double> t_s, heading_deg, roll_deg, pitch_deg;
  std::vector<bool> rest;
};

struct Simulated {
  bbx::sim::SimResult sim;
  std::vector<bbx::imu::ImuSample> calibrated;
  double declination_deg = 0.0;
};

Simulated simulate_file(const std::string& name) {
  const auto scenario = bbx::sim::load_scenario_file(std::string(BBX_TESTDATA_DIR) + "/scenarios/" + name);
  Simulated s;
  s.sim = bbx::sim::simulate(scenario, scenario.seed);
  s.declination_deg = scenario.earth.declination_deg;
  // Calibration = the inverse of the simulator's true error model (calibration.hpp models).
  const auto& e = s.sim.errors;
  bbx::calib::Calibration c;
  c.gyro.calibrated = true;
  c.gyro.bias_rads = e.gyro.bias_rads;
  c.accel.calibrated = true;
  c.accel.offset_mps2 = e.accel.offset_mps2;
  c.accel.matrix = e.accel.scale_misalignment.inverse();
  c.mag.calibrated = true;
  c.mag.hard_iron_uT = e.mag.hard_iron_uT;
  c.mag.soft_iron = e.mag.soft_iron.inverse();
  s.calibrated = bbx::calib::apply_calibration(c, s.sim.samples);
  return s;
}

// Truth in the filter's terms: nwu_from_f = nwu_from_ned * ned_from_mpu * mpu_from_f, with nwu
// on magnetic north (declination D east-positive) and F the seed alignment (180 deg about z_mpu).
Errors fuse_errors(const Simulated& s, bbx::fusion::FusionMode mode, bbx::fusion::InitMode init) {
  bbx::fusion::FuseParams p;
  p.mode = mode;
  p.init = init;
  p.alignment = bbx::fusion::Alignment::seed();
  const auto r = bbx::fusion::fuse(s.calibrated, p);
  EXPECT_EQ(r.sample_period_s, 0.01);
  const Eigen::Matrix3d nwu_from_nedmag = Eigen::Vector3d(1, -1, -1).asDiagonal();
  const Eigen::Matrix3d nedmag_from_ned =
      Eigen::AngleAxisd(-s.declination_deg / deg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d mpu_from_f = Eigen::Vector3d(-1, -1, 1).asDiagonal();
  Errors out;
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    const auto& truth = s.sim.truth[k];
    const Eigen::Matrix3d true_nwu_from_f =
        nwu_from_nedmag * nedmag_from_ned * truth.ned_from_mpu.toRotationMatrix() * mpu_from_f;
    const Eigen::Matrix3d fused = r.samples[k].nwu_from_f.toRotationMatrix();
    // Earth-frame error rotation: its rotation about the vertical is the heading error, valid
    // at any attitude (Euler yaw is not, near pitch +-90 deg).
    const Eigen::Matrix3d err = fused * true_nwu_from_f.transpose();
    out.t_s.push_back(s.sim.samples[k].t_s);
    out.heading_deg.push_back(std::atan2(err(1, 0), err(0, 0)) * deg);
    const auto e_true = bbx::fusion::euler_zyx_deg(Eigen::Quaterniond(true_nwu_from_f));
    out.roll_deg.push_back(wrap_deg(r.samples[k].euler.roll_deg - e_true.roll_deg));
    out.pitch_deg.push_back(wrap_deg(r.samples[k].euler.pitch_deg - e_true.pitch_deg));
    out.rest.push_back(truth.gyro_in_mpu_rads.norm() < 1e-9);
  }
  return out;
}

double rms(const std::vector<double>& v, const std::vector<bool>& keep) {
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < v.size(); ++k)
    if (keep[k]) sum += v[k] * v[k], ++n;
  EXPECT_GT(n, 100u);
  return std::sqrt(sum / static_cast<double>(n));
}

std::vector<bool> window(const Errors& e, double from_s, double to_s, bool rest_only) {
  std::vector<bool> keep(e.t_s.size());
  for (std::size_t k = 0; k < keep.size(); ++k)
    keep[k] = e.t_s[k] >= from_s && e.t_s[k] < to_s && (!rest_only || e.rest[k]);
  return keep;
}

double mean(const std::vector<double>& v, const std::vector<bool>& keep) {
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < v.size(); ++k)
    if (keep[k]) sum += v[k], ++n;
  EXPECT_GT(n, 100u);
  return sum / static_cast<double>(n);
}

class SimMarg : public ::testing::TestWithParam<std::tuple<const char*, bbx::fusion::InitMode>> {};

TEST_P(SimMarg, HeadingAndTiltAgainstTruth) {
  const auto& [file, init] = GetParam();
  const Simulated s = simulate_file(file);
  const Errors e = fuse_errors(s, bbx::fusion::FusionMode::marg, init);
  const double end_s = e.t_s.back() + 1.0;
  const double heading_rms = rms(e.heading_deg, window(e, 15.0, end_s, false));
  const double heading_rest_rms = rms(e.heading_deg, window(e, 15.0, end_s, true));
  const double first_15_s_rms = rms(e.heading_deg, window(e, 0.0, 15.0, false));
  const double roll_rms = rms(e.roll_deg, window(e, 15.0, end_s, true));
  const double pitch_rms = rms(e.pitch_deg, window(e, 15.0, end_s, true));
  std::cout << file << (init == bbx::fusion::InitMode::ecompass ? " ecompass" : " identity")
            << " MARG after 15 s: heading RMS " << heading_rms << " deg (at rest " << heading_rest_rms
            << "; first 15 s " << first_15_s_rms << "), roll RMS at rest " << roll_rms << " deg, pitch RMS at rest " << pitch_rms << " deg\n";
  EXPECT_LT(heading_rms, 2.0);
  EXPECT_LT(roll_rms, 1.0);
  EXPECT_LT(pitch_rms, 1.0);
}

INSTANTIATE_TEST_SUITE_P(
    Thesis, SimMarg,
    // Simulation 2 starts with a burst, so only the identity start applies (see below).
    ::testing::Values(std::make_tuple("simulation_1.json", bbx::fusion::InitMode::identity),
                      std::make_tuple("simulation_1.json", bbx::fusion::InitMode::ecompass),
                      std::make_tuple("simulation_2.json", bbx::fusion::InitMode::identity)),
    [](const auto& param_info) {
      std::string n = std::get<0>(param_info.param);
      n = n.substr(0, n.find('.'));
      return n + (std::get<1>(param_info.param) == bbx::fusion::InitMode::ecompass ? "_ecompass" : "_identity");
    });

// Simulation 2: bursts at 0-20, 40-60, 80-85 s, north-pointing rest at 20-40, 60-80, 85-90 s.
// The IMU filter's yaw error is judged relative to its own start (it has no north reference).
TEST(SimImuVsMarg, YawDriftGrowsAfterEachBurstOnlyWithoutMagnetometer) {
  const Simulated s = simulate_file("simulation_2.json");
  const Errors imu = fuse_errors(s, bbx::fusion::FusionMode::imu, bbx::fusion::InitMode::identity);
  const Errors marg = fuse_errors(s, bbx::fusion::FusionMode::marg, bbx::fusion::InitMode::identity);
  const double imu_start = imu.heading_deg.front();
  std::vector<double> drift(imu.heading_deg.size());
  for (std::size_t k = 0; k < drift.size(); ++k) drift[k] = wrap_deg(imu.heading_deg[k] - imu_start);
  const double rests[3][2] = {{21.0, 40.0}, {61.0, 80.0}, {86.0, 90.0}};
  double prev_imu = 0.0, last_marg = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double from = rests[i][0], to = rests[i][1];
    const double imu_drift = std::abs(mean(drift, window(imu, from, to, true)));
    // Flat while at rest: the drift comes from the bursts, not from time.
    const double at_rest_change =
        std::abs(mean(drift, window(imu, to - 2.0, to, true)) - mean(drift, window(imu, from, from + 2.0, true)));
    const double marg_err = rms(marg.heading_deg, window(marg, from, to, true));
    std::cout << "Simulation 2 rest " << from << "-" << to << " s (after burst " << i + 1
              << "): IMU |yaw drift since start| " << imu_drift << " deg (change during the rest "
              << at_rest_change << " deg), MARG heading RMS " << marg_err << " deg\n";
    EXPECT_GT(imu_drift, prev_imu + 0.1) << "IMU drift did not grow in burst " << i + 1;
    EXPECT_LT(at_rest_change, 0.2) << "rest " << i + 1;  // bias random walk over 19 s
    EXPECT_LT(marg_err, 0.5) << "MARG after burst " << i + 1;
    prev_imu = imu_drift;
    last_marg = marg_err;
  }
  EXPECT_GT(prev_imu, 4.0 * last_marg);
}

// Simulation 2 moves from t = 0: the e-compass start must refuse it rather than guess.
TEST(SimImuVsMarg, EcompassRefusesAMovingStart) {
  const Simulated s = simulate_file("simulation_2.json");
  bbx::fusion::FuseParams p;
  p.init = bbx::fusion::InitMode::ecompass;
  EXPECT_THROW((void)bbx::fusion::fuse(s.calibrated, p), std::runtime_error);
}

}  // namespace
