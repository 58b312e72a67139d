// The bbx filter's building blocks against constructed inputs with known truth (issue 13).
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include <bbx/fusion/bbx_ahrs.hpp>
#include <bbx/fusion/euler.hpp>
#include <bbx/fusion/filter_runs.hpp>
#include <bbx/fusion/mag_disturbance.hpp>

namespace {

using bbx::fusion::BbxAhrs;
using bbx::fusion::BbxAhrsParams;
constexpr double deg = 180.0 / 3.14159265358979323846;

// Specific force and field seen in F by a device at rest with attitude nwu_from_f.
struct Static {
  Eigen::Quaterniond nwu_from_f;
  Eigen::Vector3d accel_mps2, mag_uT;
};
Static at_rest(double roll_deg, double pitch_deg, double yaw_deg) {
  Static s;
  s.nwu_from_f = Eigen::AngleAxisd(yaw_deg / deg, Eigen::Vector3d::UnitZ()) *
                 Eigen::AngleAxisd(pitch_deg / deg, Eigen::Vector3d::UnitY()) *
                 Eigen::AngleAxisd(roll_deg / deg, Eigen::Vector3d::UnitX());
  const Eigen::Vector3d field_nwu(20.0, 0.0, -45.0);  // dip 66 deg, as in central Europe
  s.accel_mps2 = s.nwu_from_f.conjugate() * Eigen::Vector3d(0.0, 0.0, 9.81);
  s.mag_uT = s.nwu_from_f.conjugate() * field_nwu;
  return s;
}

TEST(BbxAhrs, EstimatesTheGyroBiasAtRestAndHoldsTheAttitude) {
  const Static s = at_rest(10.0, -20.0, 35.0);
  const Eigen::Vector3d bias(0.01, -0.015, 0.02);  // rad/s, within bias_max_dps
  BbxAhrs f(BbxAhrsParams{}, 0.01);
  for (int k = 0; k < 6000; ++k) f.update(bias, s.accel_mps2, s.mag_uT, true);
  EXPECT_LT((f.state().gyro_bias_rads - bias).norm(), 1e-6);
  EXPECT_LT(f.state().nwu_from_f.angularDistance(s.nwu_from_f) * deg, 0.1);
}

// The rest bias is a running mean over all supporting rest time: a new rest that starts with a
// small residual rate (handling, below the rest thresholds) hardly moves a bias learned in an
// earlier rest. (Restarting the mean at each rest set the bias to that residual.)
TEST(BbxAhrs, ANewRestKeepsTheBiasOfAnEarlierRest) {
  const Static s0 = at_rest(4.0, -6.0, 10.0);
  const Eigen::Vector3d bias(0.004, -0.006, 0.008);         // rad/s: the truth
  const Eigen::Vector3d residual(0.0, 0.0, 1.0 / deg);       // 1 deg/s, below rest_gyro_dps
  BbxAhrs f(BbxAhrsParams{}, 0.01);
  for (int k = 0; k < 2000; ++k) f.update(bias, s0.accel_mps2, s0.mag_uT, true);  // 20 s rest
  ASSERT_LT((f.state().gyro_bias_rads - bias).norm(), 1e-6);
  // 5 s turn about the vertical at 30 deg/s (consistent accelerometer and field) ...
  const double rate = 30.0 / deg;
  Eigen::Quaterniond q = s0.nwu_from_f;
  for (int k = 0; k < 500; ++k) {
    q = Eigen::AngleAxisd(rate * 0.01, Eigen::Vector3d::UnitZ()) * q;
    const Eigen::Vector3d w_f = q.conjugate() * Eigen::Vector3d(0.0, 0.0, rate);
    f.update(w_f + bias, q.conjugate() * Eigen::Vector3d(0.0, 0.0, 9.81),
             q.conjugate() * Eigen::Vector3d(20.0, 0.0, -45.0), true);
  }
  // ... then still, but the first 0.8 s with a residual rate (0.5 s to detect rest, 0.3 s used).
  const Eigen::Vector3d accel = q.conjugate() * Eigen::Vector3d(0.0, 0.0, 9.81);
  const Eigen::Vector3d mag = q.conjugate() * Eigen::Vector3d(20.0, 0.0, -45.0);
  bool at_rest = false;
  for (int k = 0; k < 80; ++k) at_rest = f.update(bias + residual, accel, mag, true).at_rest;
  EXPECT_TRUE(at_rest);
  // A low-pass of rest_bias_tau_s (3 s) over 0.3 s: about 10 % of the residual, not all of it.
  EXPECT_LT((f.state().gyro_bias_rads - bias).norm(), 0.15 * residual.norm());
}

// The next two turn the field under a still device, which at rest is a disturbance (the field
// may not turn in frame i; FieldTurningAtRestIsRejected): rest detection is held off (60 s),
// and so is the motion bias, so that only the heading correction turns the attitude.
BbxAhrsParams no_rest() {
  BbxAhrsParams p;
  p.rest_min_s = 60.0;
  p.motion_bias_tau_s = 0.0;
  return p;
}

TEST(BbxAhrs, TheMagnetometerNeverTilts) {
  const Static s = at_rest(5.0, 8.0, 0.0);
  BbxAhrs f(no_rest(), 0.01);
  for (int k = 0; k < 500; ++k) f.update(Eigen::Vector3d::Zero(), s.accel_mps2, s.mag_uT, true);
  const auto before = bbx::fusion::euler_zyx_deg(f.state().nwu_from_f);
  // A field turned 60 deg about the vertical (same norm and dip: accepted): heading follows,
  // roll and pitch stay.
  const Eigen::Vector3d turned =
      s.nwu_from_f.conjugate() * (Eigen::AngleAxisd(60.0 / deg, Eigen::Vector3d::UnitZ()) *
                                  (s.nwu_from_f * s.mag_uT));
  for (int k = 0; k < 6000; ++k) f.update(Eigen::Vector3d::Zero(), s.accel_mps2, turned, true);
  const auto after = bbx::fusion::euler_zyx_deg(f.state().nwu_from_f);
  EXPECT_NEAR(after.roll_deg, before.roll_deg, 1e-6);
  EXPECT_NEAR(after.pitch_deg, before.pitch_deg, 1e-6);
  EXPECT_GT(std::abs(after.yaw_deg - before.yaw_deg), 55.0);  // 60 s: rate-bounded, then tau 15 s
}

TEST(BbxAhrs, RateOfTheHeadingCorrectionIsBounded) {
  const Static s = at_rest(0.0, 0.0, 0.0);
  const BbxAhrsParams p = no_rest();
  BbxAhrs f(p, 0.01);
  for (int k = 0; k < 500; ++k) f.update(Eigen::Vector3d::Zero(), s.accel_mps2, s.mag_uT, true);
  // The field turns 90 deg at once (the low-passed field passes through a shorter vector, so it
  // is briefly rejected); 5 s later the correction runs, clipped, for 10 s.
  const Eigen::Vector3d turned = Eigen::AngleAxisd(90.0 / deg, Eigen::Vector3d::UnitZ()) * s.mag_uT;
  for (int k = 0; k < 500; ++k) f.update(Eigen::Vector3d::Zero(), s.accel_mps2, turned, true);
  const double yaw0 = bbx::fusion::euler_zyx_deg(f.state().nwu_from_f).yaw_deg;
  for (int k = 0; k < 1000; ++k) f.update(Eigen::Vector3d::Zero(), s.accel_mps2, turned, true);
  const double moved = std::abs(bbx::fusion::euler_zyx_deg(f.state().nwu_from_f).yaw_deg - yaw0);
  EXPECT_LE(moved, p.heading_max_rate_dps * 10.0 + 1e-6);
  EXPECT_GT(moved, p.heading_max_rate_dps * 10.0 * 0.99);
}

// At rest the field may not turn in frame i: a field turned by 20 deg about the vertical (norm
// and dip unchanged, so the norm / dip test accepts it) leaves the heading where the gyro holds it.
TEST(BbxAhrs, FieldTurningAtRestIsRejected) {
  const Static s = at_rest(3.0, -2.0, 40.0);
  BbxAhrs f(BbxAhrsParams{}, 0.01);
  for (int k = 0; k < 1000; ++k) f.update(Eigen::Vector3d::Zero(), s.accel_mps2, s.mag_uT, true);
  const double yaw0 = bbx::fusion::euler_zyx_deg(f.state().nwu_from_f).yaw_deg;
  const Eigen::Vector3d turned =
      s.nwu_from_f.conjugate() * (Eigen::AngleAxisd(20.0 / deg, Eigen::Vector3d::UnitZ()) *
                                  (s.nwu_from_f * s.mag_uT));
  bool used = true;
  for (int k = 0; k < 3000; ++k) used = f.update(Eigen::Vector3d::Zero(), s.accel_mps2, turned, true).mag_used;
  EXPECT_FALSE(used);
  // What leaks in while the 1 s low-pass passes the 6 deg tolerance (0.36 s of the 20 deg step)
  // at up to heading_max_rate_dps (2 deg/s): at most 0.72 deg, instead of following by 20.
  EXPECT_NEAR(bbx::fusion::euler_zyx_deg(f.state().nwu_from_f).yaw_deg, yaw0, 0.8);
}

TEST(MagDisturbance, RejectsNormAndDipChangesAndAdoptsASteadyNewField) {
  const auto c = bbx::fusion::make_mag_disturbance_coeffs(bbx::fusion::MagDisturbanceParams{});
  bbx::fusion::MagReference ref;
  // A field of norm n and dip d: horizontal n cos d, downward n sin d.
  const auto field = [&](double norm_uT, double dip_deg) {
    return bbx::fusion::classify_field(ref, norm_uT * std::cos(dip_deg / deg),
                                       norm_uT * std::sin(dip_deg / deg), 0.01, true, c);
  };
  EXPECT_TRUE(field(49.0, 66.0));
  EXPECT_NEAR(ref.dip.dip_rad() * deg, 66.0, 1e-12);
  EXPECT_FALSE(field(49.0 * 1.2, 66.0));  // norm off by 20 % (tolerance 10 %)
  EXPECT_FALSE(field(49.0, 66.0 + 6.5));  // dip off by 6.5 deg (tolerance 6 deg)
  EXPECT_FALSE(field(49.0, 66.0 - 6.5));
  EXPECT_TRUE(field(49.0 * 1.05, 66.0 + 5.5));
  EXPECT_TRUE(field(49.0 * 0.95, 66.0 - 5.5));
  bool accepted = false;
  int k = 0;
  for (; k < 5000 && !accepted; ++k) accepted = field(60.0, 66.0);
  EXPECT_TRUE(accepted);
  EXPECT_NEAR(k * 0.01, c.p.new_ref_s, 0.05);
  EXPECT_NEAR(ref.norm_uT, 60.0, 1e-9);
  EXPECT_NEAR(ref.dip.dip_rad() * deg, 66.0, 1e-9);
}

TEST(BbxAhrs, ValidateNamesEveryBadParameter) {
  BbxAhrsParams p;
  EXPECT_TRUE(p.validate().empty());
  p.tilt_tau_s = 0.0;
  p.heading_tau_s = std::nan("");
  p.mag.norm_tol = 2.0;
  p.heading_doubt_deg = 0.0;
  p.tilt_agree_deg = 20.0;
  EXPECT_EQ(p.validate().size(), 5u);
  EXPECT_THROW(BbxAhrs(p, 0.01), std::invalid_argument);
  EXPECT_THROW(BbxAhrs(BbxAhrsParams{}, 0.0), std::invalid_argument);
}

// Offline: a constant rotation about the vertical with a gyro bias; both directions agree.
TEST(BbxOffline, FollowsAKnownRotation) {
  const double dt = 0.01, rate = 10.0 / deg;
  const std::size_t n = 6000;
  std::vector<Eigen::Vector3d> gyro(n), accel(n), mag(n);
  std::vector<Eigen::Quaterniond> truth(n);
  const Static s0 = at_rest(3.0, -4.0, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    const double yaw = k < 1000 ? 0.0 : rate * (t - 10.0);
    truth[k] = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * s0.nwu_from_f;
    const Eigen::Vector3d w_e(0.0, 0.0, k < 1000 ? 0.0 : rate);
    gyro[k] = truth[k].conjugate() * w_e + Eigen::Vector3d(0.005, 0.0, -0.005);
    accel[k] = truth[k].conjugate() * Eigen::Vector3d(0.0, 0.0, 9.81);
    mag[k] = truth[k].conjugate() * Eigen::Vector3d(20.0, 0.0, -45.0);
  }
  const bbx::fusion::AlignedInputs in{gyro, accel, mag};
  const auto online = bbx::fusion::run_bbx(in, BbxAhrsParams{}, dt, std::nullopt);
  const auto offline = bbx::fusion::run_bbx_offline(in, BbxAhrsParams{}, dt, std::nullopt);
  double worst_online = 0.0, worst_offline = 0.0;
  for (std::size_t k = 2000; k < n; ++k) {
    worst_online = std::max(worst_online, online[k].angularDistance(truth[k]) * deg);
    worst_offline = std::max(worst_offline, offline[k].angularDistance(truth[k]) * deg);
  }
  EXPECT_LT(worst_online, 1.0);
  EXPECT_LT(worst_offline, 1.0);
}

// Tilt error: the angle between the estimated and the true vertical.
double tilt_error_deg(const BbxAhrs& f, const Eigen::Quaterniond& truth) {
  const Eigen::Vector3d up_est = f.state().nwu_from_f.conjugate() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d up_true = truth.conjugate() * Eigen::Vector3d::UnitZ();
  return std::acos(std::clamp(up_est.dot(up_true), -1.0, 1.0)) * deg;
}

// Heading error: the rotation about the vertical between estimate and truth.
double heading_error_deg(const BbxAhrs& f, const Eigen::Quaterniond& truth) {
  const Eigen::Matrix3d err = (f.state().nwu_from_f * truth.conjugate()).toRotationMatrix();
  return std::atan2(err(1, 0), err(0, 0)) * deg;
}

// Level device, braking at 4 m/s^2 with 1 m/s^2 of 15 Hz vibration (so never still), then
// standing: the rest test compares with the mean of the still interval, so rest begins
// rest_min_s after the stop (a low-pass test waited for the braking to leave it, ~1.5 s), and
// the tilt low-pass restarts from gravity then.
TEST(BbxAhrs, ARestAfterAHardStopBeginsAfterRestMinAndRestartsTheTilt) {
  const Static s = at_rest(0.0, 0.0, 0.0);
  const BbxAhrsParams p;
  BbxAhrs f(p, 0.01);
  for (int k = 0; k < 300; ++k) f.update(Eigen::Vector3d::Zero(), s.accel_mps2, s.mag_uT, true);
  for (int k = 0; k < 300; ++k) {  // specific force = -linear acceleration + gravity (up)
    const Eigen::Vector3d a(4.0, 0.0, 9.81 + std::sin(2.0 * 3.14159265358979 * 15.0 * k * 0.01 + 0.3));
    EXPECT_FALSE(f.update(Eigen::Vector3d::Zero(), a, s.mag_uT, true).at_rest);
  }
  ASSERT_GT(tilt_error_deg(f, s.nwu_from_f), 5.0);  // the braking tilted the estimate
  int rest_at = -1;
  for (int k = 0; k < 200 && rest_at < 0; ++k)
    if (f.update(Eigen::Vector3d::Zero(), s.accel_mps2, s.mag_uT, true).at_rest) rest_at = k;
  EXPECT_GE(rest_at, static_cast<int>(p.rest_min_s / 0.01) - 2);
  EXPECT_LE(rest_at, static_cast<int>(p.rest_min_s / 0.01) + 1);
  // Restarted from gravity alone: the small-angle tilt step leaves ~2 % for the next update.
  for (int k = 0; k < 5; ++k) f.update(Eigen::Vector3d::Zero(), s.accel_mps2, s.mag_uT, true);
  EXPECT_LT(tilt_error_deg(f, s.nwu_from_f), 0.01);
}

// Level device heading north (dip 66 deg), converged at rest, then accelerating at 1 m/s^2
// towards west for 8 s and at constant speed for 12 s (both with 15 Hz vibration): the tilt
// estimate takes in the acceleration (5.3 deg about north, which turns the measured field by
// tan(66 deg) = 2.25 times as much, 12 deg) and gives it back. The heading, its step shrunk while
// the accelerometer moves the tilt, follows that field by less than 3.5 deg (4.4 deg without the
// doubt, heading_doubt_deg 90).
TEST(BbxAhrs, HeadingWaitsWhileASustainedAccelerationTiltsTheEstimate) {
  const Static s = at_rest(0.0, 0.0, 0.0);
  BbxAhrs f(BbxAhrsParams{}, 0.01);
  for (int k = 0; k < 2000; ++k) f.update(Eigen::Vector3d::Zero(), s.accel_mps2, s.mag_uT, true);
  double tilt_max = 0.0, heading_max = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double vib = std::sin(2.0 * 3.14159265358979 * 15.0 * k * 0.01 + 0.3);
    const Eigen::Vector3d a(0.0, k < 800 ? 1.0 : 0.0, 9.81 + vib);
    f.update(Eigen::Vector3d::Zero(), a, s.mag_uT, true);
    tilt_max = std::max(tilt_max, tilt_error_deg(f, s.nwu_from_f));
    heading_max = std::max(heading_max, std::abs(heading_error_deg(f, s.nwu_from_f)));
  }
  EXPECT_GT(tilt_max, 5.0);
  EXPECT_LT(heading_max, 3.5);
}

// Level device turning 180 deg about the vertical at 30 deg/s with a 0.5 % cross-axis gyro error
// (the z rate leaks into x): the gyro alone tilts the attitude by 0.9 deg; the accelerometer,
// exact here, agrees with the estimate within tilt_agree_deg, so the faster gain keeps the tilt
// error below 0.25 deg through the turn (0.38 deg with tilt_agree_deg 0).
TEST(BbxAhrs, AGyroCrossAxisErrorInATurnIsRemovedWhileTheAccelerometerAgrees) {
  const Static s0 = at_rest(0.0, 0.0, 0.0);
  BbxAhrs f(BbxAhrsParams{}, 0.01);
  for (int k = 0; k < 300; ++k) f.update(Eigen::Vector3d::Zero(), s0.accel_mps2, s0.mag_uT, true);
  const double rate = 30.0 / deg;
  Eigen::Quaterniond q = s0.nwu_from_f;
  double tilt_max = 0.0;
  for (int k = 0; k < 600; ++k) {
    q = Eigen::AngleAxisd(rate * 0.01, Eigen::Vector3d::UnitZ()) * q;
    f.update(Eigen::Vector3d(0.005 * rate, 0.0, rate), q.conjugate() * Eigen::Vector3d(0.0, 0.0, 9.81),
             q.conjugate() * Eigen::Vector3d(20.0, 0.0, -45.0), true);
    tilt_max = std::max(tilt_max, tilt_error_deg(f, q));
  }
  EXPECT_LT(tilt_max, 0.25);
}

}  // namespace
