// Gyro bias (thesis 2.10) and static-interval detection on constructed signals.
#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include <bbx/calib/gyro_fit.hpp>
#include <bbx/calib/static_detector.hpp>
#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>

namespace bbx::calib {
namespace {

constexpr double dps = imu::rad_per_deg;

struct Capture {
  std::vector<Eigen::Vector3d> gyro;
  std::vector<Eigen::Vector3d> accel;
};

// Static with white noise (seeded), plus optional rotation bursts [begin, end) at 30 dps.
Capture capture(std::size_t n, const Eigen::Vector3d& bias, double sigma_dps,
                std::vector<std::pair<std::size_t, std::size_t>> bursts = {}) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n01(0.0, 1.0);
  Capture c;
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3d w = bias + sigma_dps * dps * Eigen::Vector3d(n01(rng), n01(rng), n01(rng));
    Eigen::Vector3d a(0.0, 0.0, imu::standard_gravity_mps2);
    a += 0.003 * Eigen::Vector3d(n01(rng), n01(rng), n01(rng));
    for (const auto& [b, e] : bursts) {
      if (i >= b && i < e) {
        const double ph = static_cast<double>(i - b) / static_cast<double>(e - b) * std::numbers::pi;
        w.z() += 30.0 * dps * std::sin(ph);
        a.x() += 0.5 * std::sin(2.0 * ph);
      }
    }
    c.gyro.push_back(w);
    c.accel.push_back(a);
  }
  return c;
}

TEST(GyroBias, MeanOfStaticCaptureIsEquation210) {
  // Noise-free: the mean is exactly the bias (thesis 4.1 counts at 131 LSB/dps).
  const Eigen::Vector3d bias = Eigen::Vector3d(66.583, 66.710, 44.185) / 131.0 * dps;
  std::vector<Eigen::Vector3d> g(1000, bias);
  g[10] += Eigen::Vector3d(1e-4, 0, 0);
  g[11] -= Eigen::Vector3d(1e-4, 0, 0);
  const GyroBiasResult r = fit_gyro_bias(g, {});
  EXPECT_LT((r.bias_rads - bias).norm(), 1e-15);
  EXPECT_EQ(r.samples_used, 1000u);
  EXPECT_TRUE(r.report.passed());
}

TEST(GyroBias, MotionDuringStaticCaptureIsReported) {
  const Eigen::Vector3d bias(0.01, -0.02, 0.005);
  const Capture c = capture(1000, bias, 0.1, {{400, 500}});
  const GyroBiasResult r = fit_gyro_bias(c.gyro, c.accel);
  EXPECT_FALSE(r.report.passed());
  bool motion = false;
  for (const auto& g : failed_gates(r.report.gates)) motion = motion || g.name == "gyro.motion";
  EXPECT_TRUE(motion);
  // The static-interval variant averages only the quiet parts and recovers the bias.
  const GyroBiasResult s = fit_gyro_bias_static_intervals(c.gyro, c.accel);
  EXPECT_TRUE(s.report.passed());
  EXPECT_LT((s.bias_rads - bias).cwiseAbs().maxCoeff() / dps, 0.02);
  EXPECT_LT(s.samples_used, 900u);
}

TEST(StaticDetector, FindsTheStaticIntervalsBetweenBursts) {
  const Capture c = capture(3000, Eigen::Vector3d::Zero(), 0.1, {{1000, 1200}, {2000, 2150}});
  const StaticDetection d = detect_static_intervals(c.gyro, c.accel);
  ASSERT_EQ(d.intervals.size(), 3u);
  EXPECT_EQ(d.intervals[0].begin, 0u);
  EXPECT_LE(d.intervals[0].end, 1000u);
  EXPECT_GE(d.intervals[0].end, 900u);
  EXPECT_GE(d.intervals[1].begin, 1200u);
  EXPECT_LE(d.intervals[1].begin, 1300u);
  EXPECT_LE(d.intervals[1].end, 2000u);
  EXPECT_GE(d.intervals[2].begin, 2150u);
  EXPECT_EQ(d.intervals[2].end, 3000u);
}

TEST(StaticDetector, AllStaticCaptureHasNoMovingSamples) {
  const Capture c = capture(2000, Eigen::Vector3d(0.01, 0.0, 0.0), 0.1);
  const StaticDetection d = detect_static_intervals(c.gyro, c.accel);
  EXPECT_EQ(d.moving_samples, 0u);
  ASSERT_EQ(d.intervals.size(), 1u);
  EXPECT_EQ(d.intervals[0].size(), 2000u);
}

}  // namespace
}  // namespace bbx::calib
