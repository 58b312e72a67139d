// Acceptance tests (issue 4, items 1, 3, 5) on libs/sim captures with known device errors.
// Tolerances are the issue's, stated at the noise floor of the simulated datasheet noise:
//   mag (10k samples, full sphere, 0.3 uT noise): hard iron <= 0.3 uT, soft iron <= 0.5 %
//   accel (24 static poses): offsets <= 3 mg, scales <= 0.1 %
//   gyro (1000 static samples, 0.01 dps/sqrt(Hz)): bias <= 0.01 dps
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <bbx/calib/accel_fit.hpp>
#include <bbx/calib/gyro_fit.hpp>
#include <bbx/calib/imu_model.hpp>
#include <bbx/calib/mag_fit.hpp>
#include <bbx/calib/static_detector.hpp>
#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>
#include <bbx/sim/scenario_builders.hpp>
#include <bbx/sim/offline_run.hpp>

#include "constructed.hpp"

namespace bbx::calib {
namespace {

constexpr double mg = imu::standard_gravity_mps2 / 1000.0;
constexpr double dps = imu::rad_per_deg;
constexpr std::uint64_t seed = 20261214;

std::vector<Eigen::Vector3d> mag_points(const sim::SimResult& r) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& s : r.samples) {
    if ((s.flags & (imu::flag_mag_overflow | imu::flag_mag_not_ready)) == 0) out.push_back(s.mag_uT);
  }
  return out;
}

bool names_gate(const FitReport& r, const std::string& name) {
  for (const auto& g : failed_gates(r.gates)) {
    if (g.name == name) return true;
  }
  return false;
}

TEST(Acceptance, MagFullSphere10kRecoversHardAndSoftIron) {
  const sim::SimResult sr = sim::simulate(sim::mag_tumble(10000, 180.0), seed);
  const auto pts = mag_points(sr);
  ASSERT_GE(pts.size(), 9900u);
  const MagFitResult r = fit_mag_ellipsoid(pts, "sym");
  EXPECT_TRUE(r.report.passed());
  const double hi_err = (r.hard_iron_uT - sr.errors.mag.hard_iron_uT).cwiseAbs().maxCoeff();
  const Eigen::Matrix3d A = test::sym_correction_truth(sr.errors.mag.soft_iron);
  const double si_err = (r.soft_iron - A).norm() / A.norm();
  RecordProperty("hard_iron_max_err_uT", std::to_string(hi_err));
  RecordProperty("soft_iron_rel_err", std::to_string(si_err));
  EXPECT_LE(hi_err, 0.3);
  EXPECT_LE(si_err, 0.005);
  const double field = sr.truth.front().mag_in_mag_uT.norm() *
                       std::cbrt(std::abs(sr.errors.mag.soft_iron.determinant()));
  EXPECT_NEAR(r.field_uT, field, 0.1);
  std::printf("[calib] mag full sphere: |hard iron err| max %.4f uT, soft iron rel err %.5f, "
              "coverage %.3f, residual %.2f %%\n",
              hi_err, si_err, r.report.quality.at("coverage_fraction"),
              r.report.quality.at("residual_rms_percent"));
}

TEST(Acceptance, MagSixtyDegreeCapIsRefusedByCoverage) {
  const sim::SimResult sr = sim::simulate(sim::mag_tumble(10000, 60.0), seed);
  const MagFitResult r = fit_mag_ellipsoid(mag_points(sr), "sym");
  EXPECT_FALSE(r.report.passed());
  EXPECT_TRUE(names_gate(r.report, "mag.coverage"));
  std::printf("[calib] 60-deg cap: coverage %.3f (limit 0.5)\n", r.report.quality.at("coverage_fraction"));
}

TEST(Acceptance, CarLikeCaptureIsRefusedIn3DAndFittedIn2D) {
  const sim::SimResult sr = sim::simulate(sim::car_like(150.0, 3.0), seed);
  const auto pts = mag_points(sr);
  for (const char* shape : {"sym", "auto"}) {
    const MagFitResult r = fit_mag_ellipsoid(pts, shape);
    EXPECT_FALSE(r.report.passed()) << shape;
    EXPECT_TRUE(names_gate(r.report, "mag.planarity")) << shape;
  }
  const MagFitResult h = fit_mag_2d(pts);
  EXPECT_TRUE(h.report.passed());
  EXPECT_EQ(h.report.model, "2d_horizontal");
  // Heading check against truth: the corrected in-plane direction must follow the true field's
  // in-plane direction up to one constant rotation (the 2-D soft-iron gauge).
  const Eigen::Vector3d n(h.report.quality.at("plane_normal_x"), h.report.quality.at("plane_normal_y"),
                          h.report.quality.at("plane_normal_z"));
  const Eigen::Vector3d e1 = n.unitOrthogonal();
  const Eigen::Vector3d e2 = n.cross(e1);
  std::vector<double> d;
  double sx = 0.0, sy = 0.0;
  for (std::size_t i = 0; i < sr.samples.size(); ++i) {
    const auto& s = sr.samples[i];
    if ((s.flags & (imu::flag_mag_overflow | imu::flag_mag_not_ready)) != 0) continue;
    const Eigen::Vector3d c = h.soft_iron * (s.mag_uT - h.hard_iron_uT);
    const Eigen::Vector3d t = sr.truth[i].mag_in_mag_uT;
    const double diff = std::remainder(std::atan2(c.dot(e2), c.dot(e1)) - std::atan2(t.dot(e2), t.dot(e1)),
                                       2.0 * std::numbers::pi);
    d.push_back(diff);
    sx += std::cos(diff);
    sy += std::sin(diff);
  }
  const double mean = std::atan2(sy, sx);
  double worst = 0.0;
  double ss = 0.0;
  for (double x : d) {
    const double e = std::abs(std::remainder(x - mean, 2.0 * std::numbers::pi)) / dps;
    worst = std::max(worst, e);
    ss += e * e;
  }
  const double rms = std::sqrt(ss / static_cast<double>(d.size()));
  std::printf("[calib] car-like 2-D fit: heading error rms %.2f deg, max %.2f deg, residual %.2f %%\n",
              rms, worst, h.report.quality.at("residual_rms_percent"));
  EXPECT_LT(rms, 2.0);
  EXPECT_LT(worst, 8.0);
}

// Static pose means of a multi-pose capture (static detector, no manual cutting).
std::vector<Eigen::Vector3d> pose_means(const sim::SimResult& sr) {
  std::vector<Eigen::Vector3d> g, a;
  for (const auto& s : sr.samples) {
    g.push_back(s.gyro_rads);
    a.push_back(s.accel_mps2);
  }
  const StaticDetection det = detect_static_intervals(g, a);
  std::vector<Eigen::Vector3d> out;
  for (const auto& iv : det.intervals) out.push_back(iv.accel_mean_mps2);
  return out;
}

TEST(Acceptance, AccelMultiPoseRecoversOffsetsAndScales) {
  const sim::SimResult sr = sim::simulate(sim::multi_pose_static(24, 0), seed);
  const auto poses = pose_means(sr);
  ASSERT_GE(poses.size(), 20u);
  AccelFitParams p;
  p.gravity_mps2 = sim::EarthParams{}.gravity_mps2;  // the capture's local gravity
  const AccelFitResult r = fit_accel_lsq(poses, p);
  EXPECT_TRUE(r.report.passed());
  EXPECT_EQ(r.report.model, "misalignment");
  const Eigen::Vector3d off_err = (r.offset_mps2 - sr.errors.accel.offset_mps2).cwiseAbs() / mg;
  // The sim's scale/misalignment matrix S is upper triangular, as ours: the correction is S^-1.
  const Eigen::Matrix3d Sinv = sr.errors.accel.scale_misalignment.inverse();
  const Eigen::Vector3d scale_err = (r.matrix.diagonal() - Sinv.diagonal()).cwiseQuotient(Sinv.diagonal()).cwiseAbs();
  std::printf("[calib] accel 24 poses: offset err max %.3f mg, scale err max %.5f %%, residual %.3f mg\n",
              off_err.maxCoeff(), 100.0 * scale_err.maxCoeff(),
              r.report.quality.at("norm_error_rms_after_mg"));
  EXPECT_LE(off_err.maxCoeff(), 3.0);
  EXPECT_LE(scale_err.maxCoeff(), 0.001);
  EXPECT_LT((r.matrix - Sinv).cwiseAbs().maxCoeff(), 0.001);
}

TEST(Acceptance, AccelSixPointFromSimulatedPoses) {
  const sim::SimResult sr = sim::simulate(sim::six_point_poses(0), seed);
  const auto six = six_point_from_poses(pose_means(sr));
  ASSERT_TRUE(six.has_value());
  AccelFitParams p;
  p.gravity_mps2 = sim::EarthParams{}.gravity_mps2;
  const AccelFitResult r = fit_accel_six_point(*six, p);
  EXPECT_TRUE(r.report.passed());
  // Six-point ignores cross-axis terms: offsets agree to the cross-axis level (a few mg).
  const double off_err = (r.offset_mps2 - sr.errors.accel.offset_mps2).cwiseAbs().maxCoeff() / mg;
  EXPECT_LE(off_err, 10.0);
}

TEST(Acceptance, GyroBiasFrom1000StaticSamples) {
  const sim::SimResult sr = sim::simulate(sim::static_capture(1000, 0, 0), seed);
  ASSERT_GE(sr.samples.size(), 1000u);
  std::vector<Eigen::Vector3d> g, a;
  for (std::size_t i = sr.samples.size() - 1000; i < sr.samples.size(); ++i) {
    g.push_back(sr.samples[i].gyro_rads);
    a.push_back(sr.samples[i].accel_mps2);
  }
  const GyroBiasResult r = fit_gyro_bias(g, a);
  EXPECT_TRUE(r.report.passed());
  Eigen::Vector3d truth = Eigen::Vector3d::Zero();
  for (std::size_t i = sr.samples.size() - 1000; i < sr.samples.size(); ++i) truth += sr.gyro_bias_rads[i];
  truth /= 1000.0;
  const double err = (r.bias_rads - truth).cwiseAbs().maxCoeff() / dps;
  std::printf("[calib] gyro 1000 samples: bias err max %.4f dps\n", err);
  EXPECT_LE(err, 0.01);
}

TEST(Acceptance, CalibrationAt2g250dpsAppliesTo8g2000dps) {
  // Calibrate at +-2 g / +-250 dps.
  const sim::SimResult cal_poses = sim::simulate(sim::multi_pose_static(24, 0), seed);
  AccelFitParams p;
  p.gravity_mps2 = sim::EarthParams{}.gravity_mps2;
  const AccelFitResult af = fit_accel_lsq(pose_means(cal_poses), p);
  const sim::SimResult cal_static = sim::simulate(sim::static_capture(1000, 0, 0), seed);
  std::vector<Eigen::Vector3d> g;
  for (const auto& s : cal_static.samples) g.push_back(s.gyro_rads);
  const GyroBiasResult gf = fit_gyro_bias(g, {});
  Calibration cal;
  cal.accel.calibrated = cal.gyro.calibrated = true;
  cal.accel.offset_mps2 = af.offset_mps2;
  cal.accel.matrix = af.matrix;
  cal.gyro.bias_rads = gf.bias_rads;
  const ImuModel model(cal);

  // The same device recorded at +-8 g / +-2000 dps (the operation scales).
  sim::Scenario sc = sim::multi_pose_static(24, 2);
  sc.sensor.gyro_fs_code = 3;
  const sim::SimResult op = sim::simulate(sc, seed + 1);
  std::vector<Eigen::Vector3d> gg, aa;
  for (const auto& s : op.samples) {
    gg.push_back(s.gyro_rads);
    aa.push_back(s.accel_mps2);
  }
  const StaticDetection det = detect_static_intervals(gg, aa);
  ASSERT_GE(det.intervals.size(), 20u);
  double worst_mg = 0.0, worst_dps = 0.0, worst_raw_mg = 0.0;
  for (const auto& iv : det.intervals) {
    Eigen::Vector3d truth_f = Eigen::Vector3d::Zero();
    for (std::size_t k = iv.begin; k < iv.end; ++k) truth_f += op.truth[k].accel_in_mpu_mps2;
    truth_f /= static_cast<double>(iv.size());
    worst_mg = std::max(worst_mg, (model.accel_mps2(iv.accel_mean_mps2) - truth_f).cwiseAbs().maxCoeff() / mg);
    worst_raw_mg = std::max(worst_raw_mg, (iv.accel_mean_mps2 - truth_f).cwiseAbs().maxCoeff() / mg);
    worst_dps = std::max(worst_dps, model.gyro_rads(iv.gyro_mean_rads).cwiseAbs().maxCoeff() / dps);
  }
  std::printf("[calib] 2g/250dps calibration on 8g/2000dps data: accel err max %.3f mg (raw %.1f mg), "
              "gyro static err max %.4f dps\n", worst_mg, worst_raw_mg, worst_dps);
  EXPECT_LE(worst_mg, 3.0);
  EXPECT_GT(worst_raw_mg, 50.0);  // the uncalibrated data were far off: the test can fail
  EXPECT_LE(worst_dps, 0.05);
}

}  // namespace
}  // namespace bbx::calib
