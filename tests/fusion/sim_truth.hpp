#pragma once
// Shared by the simulator-based fusion tests: simulate a bundled scenario, calibrate it with the
// simulator's true device errors, fuse, and express the errors against the simulator's truth.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <bbx/calib/imu_model.hpp>
#include <bbx/fusion/fuse.hpp>
#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>
#include <bbx/sim/scenario_json.hpp>
#include <bbx/sim/offline_run.hpp>

namespace bbx_test {


constexpr double deg = 180.0 / 3.14159265358979323846;

inline double wrap_deg(double a) {
  while (a > 180.0) a -= 360.0;
  while (a <= -180.0) a += 360.0;
  return a;
}

struct Errors {
  std::vector<double> t_s, heading_deg, roll_deg, pitch_deg;
  /// Angle between the true and the estimated vertical (BROAD's inclination error), valid at any
  /// attitude (Euler roll / pitch differences are not, e.g. upside down).
  std::vector<double> inclination_deg;
  std::vector<bool> rest;
};

struct Simulated {
  bbx::sim::SimResult sim;
  std::vector<bbx::imu::ImuSample> calibrated;
  double declination_deg = 0.0;
};

// The calibration that inverts the simulator's true error model (calibration.hpp models).
inline bbx::calib::Calibration true_calibration(const bbx::sim::DeviceErrors& e) {
  bbx::calib::Calibration c;
  c.gyro.calibrated = true;
  c.gyro.bias_rads = e.gyro.bias_rads;
  c.accel.calibrated = true;
  c.accel.offset_mps2 = e.accel.offset_mps2;
  c.accel.matrix = e.accel.scale_misalignment.inverse();
  c.mag.calibrated = true;
  c.mag.hard_iron_uT = e.mag.hard_iron_uT;
  c.mag.soft_iron = e.mag.soft_iron.inverse();
  return c;
}

// Calibrates s.sim.samples into s.calibrated.
inline void calibrate(Simulated& s) {
  s.calibrated = bbx::calib::apply_calibration(true_calibration(s.sim.errors), s.sim.samples);
}

inline Simulated simulate_file(const std::string& name) {
  const auto scenario = bbx::sim::load_scenario_file(std::string(BBX_TESTDATA_DIR) + "/scenarios/" + name);
  Simulated s;
  s.sim = bbx::sim::simulate(scenario, scenario.seed);
  s.declination_deg = scenario.earth.declination_deg;
  calibrate(s);
  return s;
}

// Errors of a fusion result against the true attitudes ned_from_mpu (one per output sample),
// in the filter's terms: nwu_from_f = nwu_from_ned * ned_from_mpu * mpu_from_f, with nwu on
// magnetic north (declination D east-positive) and F the seed alignment (180 deg about z_mpu).
inline Errors orientation_errors(const bbx::fusion::FusionResult& r,
                                 const std::vector<Eigen::Quaterniond>& ned_from_mpu,
                                 const std::vector<double>& t_s, const std::vector<bool>& rest,
                                 double declination_deg) {
  EXPECT_EQ(r.samples.size(), ned_from_mpu.size());
  const Eigen::Matrix3d nwu_from_nedmag = Eigen::Vector3d(1, -1, -1).asDiagonal();
  const Eigen::Matrix3d nedmag_from_ned =
      Eigen::AngleAxisd(-declination_deg / deg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d mpu_from_f = Eigen::Vector3d(-1, -1, 1).asDiagonal();
  Errors out;
  for (std::size_t k = 0; k < r.samples.size() && k < ned_from_mpu.size(); ++k) {
    const Eigen::Matrix3d true_nwu_from_f =
        nwu_from_nedmag * nedmag_from_ned * ned_from_mpu[k].toRotationMatrix() * mpu_from_f;
    const Eigen::Matrix3d fused = r.samples[k].nwu_from_f.toRotationMatrix();
    // Earth-frame error rotation: its rotation about the vertical is the heading error, valid
    // at any attitude (Euler yaw is not, near pitch +-90 deg).
    const Eigen::Matrix3d err = fused * true_nwu_from_f.transpose();
    out.t_s.push_back(t_s[k]);
    out.heading_deg.push_back(std::atan2(err(1, 0), err(0, 0)) * deg);
    out.inclination_deg.push_back(std::acos(std::clamp(err(2, 2), -1.0, 1.0)) * deg);
    const auto e_true = bbx::fusion::euler_zyx_deg(Eigen::Quaterniond(true_nwu_from_f));
    out.roll_deg.push_back(wrap_deg(r.samples[k].euler.roll_deg - e_true.roll_deg));
    out.pitch_deg.push_back(wrap_deg(r.samples[k].euler.pitch_deg - e_true.pitch_deg));
    out.rest.push_back(rest[k]);
  }
  return out;
}

inline Errors fuse_errors(const Simulated& s, const bbx::fusion::FuseParams& p) {
  const auto r = bbx::fusion::fuse(s.calibrated, p);
  EXPECT_EQ(r.sample_period_s, 0.01);
  std::vector<Eigen::Quaterniond> truth;
  std::vector<double> t_s;
  std::vector<bool> rest;
  for (std::size_t k = 0; k < s.sim.samples.size(); ++k) {
    truth.push_back(s.sim.truth[k].ned_from_mpu);
    t_s.push_back(s.sim.samples[k].t_s);
    rest.push_back(s.sim.truth[k].gyro_in_mpu_rads.norm() < 1e-9);
  }
  return orientation_errors(r, truth, t_s, rest, s.declination_deg);
}

inline Errors fuse_errors(const Simulated& s, bbx::fusion::FusionMode mode,
                          bbx::fusion::InitMode init,
                          bbx::fusion::FilterKind filter = bbx::fusion::FilterKind::madgwick) {
  bbx::fusion::FuseParams p;
  p.mode = mode;
  p.init = init;
  p.filter = filter;
  p.alignment = bbx::fusion::Alignment::seed();
  return fuse_errors(s, p);
}

inline double rms(const std::vector<double>& v, const std::vector<bool>& keep) {
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < v.size(); ++k)
    if (keep[k]) sum += v[k] * v[k], ++n;
  EXPECT_GT(n, 100u);
  return std::sqrt(sum / static_cast<double>(n));
}

inline double tilt_rms(const Errors& e, const std::vector<bool>& keep) {
  std::vector<double> tilt(e.roll_deg.size());
  for (std::size_t k = 0; k < tilt.size(); ++k) tilt[k] = std::hypot(e.roll_deg[k], e.pitch_deg[k]);
  return rms(tilt, keep);
}

inline std::vector<bool> window(const Errors& e, double from_s, double to_s, bool rest_only) {
  std::vector<bool> keep(e.t_s.size());
  for (std::size_t k = 0; k < keep.size(); ++k)
    keep[k] = e.t_s[k] >= from_s && e.t_s[k] < to_s && (!rest_only || e.rest[k]);
  return keep;
}

inline double mean(const std::vector<double>& v, const std::vector<bool>& keep) {
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < v.size(); ++k)
    if (keep[k]) sum += v[k], ++n;
  EXPECT_GT(n, 100u);
  return sum / static_cast<double>(n);
}

}  // namespace bbx_test
