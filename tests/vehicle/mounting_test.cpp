// Mounting estimate against libs/sim truth: random mounting rotations on a simulated drive
// (rest, launch, turns, braking, rest). The IMU is calibrated with the simulator's true errors;
// GPS records are built from the true speed at 1 Hz with 0.05 m/s noise and the format-1 stamp
// delay, so the estimate sees what a dump holds.
#include <bbx/vehicle/mounting.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <bbx/sim/offline_run.hpp>

namespace {

using bbx::vehicle::Mounting;
using Eigen::Matrix3d;
constexpr double kDeg = std::numbers::pi / 180.0;

bbx::sim::Scenario drive(const Matrix3d& body_from_mpu, std::uint64_t seed) {
  using namespace bbx::sim;
  Scenario s;
  s.name = "mounting_drive";
  s.seed = seed;
  s.initial_heading_deg = 40.0;
  s.body_from_mpu = body_from_mpu;
  PoseSegment rest;
  rest.duration_s = 4.0;
  rest.transition_s = 0.0;
  rest.heading_deg = 40.0;
  s.segments.emplace_back(rest);
  s.segments.emplace_back(DriveSegment{8.0, 40.0, 0.0, 0.0});
  s.segments.emplace_back(DriveSegment{8.0, 30.0, 90.0, 1.5});
  s.segments.emplace_back(DriveSegment{6.0, 55.0, -45.0, 0.0});
  s.segments.emplace_back(DriveSegment{6.0, 0.0, 0.0, 0.0});
  PoseSegment hold;
  hold.duration_s = 3.0;
  hold.hold = true;
  s.segments.emplace_back(hold);
  Vibration v;
  v.t_start_s = 4.0;
  v.t_end_s = 32.0;
  v.seed = seed + 3;
  s.vibration.push_back(v);
  return s;
}

struct Data {
  std::vector<bbx::imu::ImuSample> imu;
  std::vector<bbx::parse::GpsRecord> gps;
};

Data dump_like(const bbx::sim::Scenario& s, double stamp_delay_s = 0.12) {
  const auto r = bbx::sim::simulate(s, s.seed);
  Data d;
  const Matrix3d sa_inv = r.errors.accel.scale_misalignment.inverse();
  const Matrix3d sg_inv = r.errors.gyro.scale_misalignment.inverse();
  for (std::size_t i = 0; i < r.samples.size(); ++i) {
    bbx::imu::ImuSample x = r.samples[i];
    x.accel_mps2 = sa_inv * (x.accel_mps2 - r.accel_offset_mps2[i]);
    x.gyro_rads = sg_inv * (x.gyro_rads - r.gyro_bias_rads[i]);
    d.imu.push_back(x);
  }
  std::mt19937_64 rng(s.seed);
  std::normal_distribution<double> noise(0.0, 0.05);
  for (std::size_t i = 0; i < r.truth.size(); i += 100) {
    bbx::parse::GpsRecord g;
    g.valid_fix = true;
    g.speed_knots = std::max(0.0, r.truth[i].speed_mps + noise(rng)) * 3600.0 / 1852.0;
    g.t_s = r.truth[i].t_s + stamp_delay_s;
    g.fix_t_s = *g.t_s - bbx::parse::format1_record_fix_delay_s;  // the parser's format-1 rule
    g.fix_time_source = bbx::parse::FixTimeSource::record_stamp;
    d.gps.push_back(g);
  }
  return d;
}

Matrix3d random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

void expect_close(const Mounting& m, const Matrix3d& truth) {
  ASSERT_TRUE(m.valid) << (m.problems.empty() ? "" : m.problems.front());
  const double err = bbx::vehicle::rotation_angle_deg(m.body_from_mpu, truth);
  EXPECT_LT(err, 1.0) << "tilt sigma " << m.tilt_uncertainty_deg << " heading sigma "
                      << m.heading_uncertainty_deg;
  // The stated uncertainty means something: the error is inside 3 sigma.
  EXPECT_LT(err, 3.0 * m.uncertainty_deg);
  EXPECT_GT(m.evidence.rest_windows, 3u);
  EXPECT_GT(m.evidence.gps_intervals, 20u);
  EXPECT_NEAR(m.evidence.accel_scale, 1.0, 0.1);
}

TEST(Mounting, RandomRotations) {
  std::mt19937_64 rng(20261216);
  for (int trial = 0; trial < 8; ++trial) {
    const Matrix3d truth = random_rotation(rng);
    const Data d = dump_like(drive(truth, 100 + static_cast<std::uint64_t>(trial)));
    SCOPED_TRACE(trial);
    expect_close(bbx::vehicle::estimate_mounting(d.imu, d.gps), truth);
  }
}

TEST(Mounting, SeedBoxAndTurnedTiltedBox) {
  const Matrix3d seed = bbx::vehicle::seed_mounting().body_from_mpu;
  // Box turned 90 deg about vertical and tilted 10 deg (the unusual-mounting scenario).
  const Matrix3d turned = seed * Eigen::AngleAxisd(90.0 * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                          Eigen::AngleAxisd(10.0 * kDeg, Eigen::Vector3d::UnitX()).toRotationMatrix();
  for (const Matrix3d& truth : {seed, turned}) {
    const Data d = dump_like(drive(truth, 5));
    const Mounting m = bbx::vehicle::estimate_mounting(d.imu, d.gps);
    expect_close(m, truth);
    EXPECT_EQ(m.method, bbx::vehicle::MountingMethod::estimated);
  }
}

TEST(Mounting, NoMotionIsNotValid) {
  auto s = drive(Matrix3d::Identity(), 9);
  s.segments.resize(1);
  s.segments.push_back(s.segments.front());
  s.vibration.clear();
  const Data d = dump_like(s);
  const Mounting m = bbx::vehicle::estimate_mounting(d.imu, d.gps);
  EXPECT_FALSE(m.valid);
  EXPECT_GT(m.evidence.rest_windows, 3u);
  ASSERT_FALSE(m.problems.empty());
}

TEST(Mounting, NoRestIsNotValid) {
  const Data d = dump_like(drive(Matrix3d::Identity(), 10));
  std::vector<bbx::imu::ImuSample> moving;
  for (const auto& x : d.imu)
    if (x.t_s > 6.0 && x.t_s < 30.0) moving.push_back(x);
  const Mounting m = bbx::vehicle::estimate_mounting(moving, d.gps);
  EXPECT_FALSE(m.valid);
  EXPECT_EQ(m.evidence.rest_windows, 0u);
}

TEST(Mounting, Overrides) {
  EXPECT_TRUE(bbx::vehicle::identity_mounting().body_from_mpu.isIdentity());
  EXPECT_EQ(bbx::vehicle::seed_mounting().body_from_mpu, Matrix3d(Eigen::Vector3d(-1, 1, -1).asDiagonal()));
  const Mounting f = bbx::vehicle::mounting_from_json(
      R"({"body_from_mpu": [[0, 1, 0], [-1, 0, 0], [0, 0, 1]], "uncertainty_deg": 0.5})");
  ASSERT_TRUE(f.valid);
  EXPECT_NEAR(f.body_from_mpu(0, 1), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(f.uncertainty_deg, 0.5);
  EXPECT_EQ(f.method, bbx::vehicle::MountingMethod::user);
  // event.json's mounting object is accepted as a file.
  EXPECT_TRUE(bbx::vehicle::mounting_from_json(
      R"({"mounting": {"body_from_mpu": [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}})").valid);
  EXPECT_FALSE(bbx::vehicle::mounting_from_json(R"({"body_from_mpu": [[2, 0, 0], [0, 1, 0], [0, 0, 1]]})").valid);
  EXPECT_FALSE(bbx::vehicle::mounting_from_json(R"({"body_from_mpu": [[-1, 0, 0], [0, 1, 0], [0, 0, 1]]})").valid);
  EXPECT_FALSE(bbx::vehicle::mounting_from_json("not json").valid);
  EXPECT_FALSE(bbx::vehicle::mounting_from_json(R"({"body_from_mpu": [1, 2]})").valid);
}

TEST(Mounting, ParamsValidate) {
  EXPECT_TRUE(bbx::vehicle::MountingParams{}.validate().empty());
  bbx::vehicle::MountingParams p;
  p.rest_window_s = 0.0;
  EXPECT_FALSE(p.validate().empty());
  EXPECT_THROW((void)bbx::vehicle::estimate_mounting({}, {}, p), std::invalid_argument);
}

}  // namespace
