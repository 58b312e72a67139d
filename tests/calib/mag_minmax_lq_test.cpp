// Min/max (thesis 2.22, thesis 2.23, thesis 2.24, thesis 2.25) and Appendix A calibracao_lq on
// constructed data.
#include <gtest/gtest.h>

#include <bbx/calib/mag_fit.hpp>
#include <bbx/calib/mag_quality.hpp>

#include "constructed.hpp"

namespace bbx::calib {
namespace {

TEST(MagMinMax, Equations222To225) {
  MinMax e;
  e.min_uT = Eigen::Vector3d(-10.0, -20.0, -30.0);
  e.max_uT = Eigen::Vector3d(30.0, 10.0, 50.0);
  const MagFitResult r = fit_mag_minmax(e);
  // V = (max+min)/2; delta = (max-min)/2 = (20, 15, 40); avg = 25; W^-1 = diag(avg/delta).
  EXPECT_EQ(r.hard_iron_uT, Eigen::Vector3d(10.0, -5.0, 10.0));
  EXPECT_DOUBLE_EQ(r.soft_iron(0, 0), 25.0 / 20.0);
  EXPECT_DOUBLE_EQ(r.soft_iron(1, 1), 25.0 / 15.0);
  EXPECT_DOUBLE_EQ(r.soft_iron(2, 2), 25.0 / 40.0);
  EXPECT_DOUBLE_EQ(r.soft_iron(0, 1), 0.0);
  EXPECT_DOUBLE_EQ(r.field_uT, 25.0);
}

TEST(MagMinMax, FromSamplesUsesTheExtremes) {
  const std::vector<Eigen::Vector3d> pts{{1, 2, 3}, {-4, 8, 0}, {2, -6, 9}, {0, 0, -1}};
  const MinMax m = compute_min_max(pts);
  EXPECT_EQ(m.min_uT, Eigen::Vector3d(-4, -6, -1));
  EXPECT_EQ(m.max_uT, Eigen::Vector3d(2, 8, 9));
}

class LqTest : public ::testing::Test {
 protected:
  const Eigen::Vector3d centre{12.0, -7.0, 30.0};
  const Eigen::Vector3d radius{30.0, 25.0, 35.0};
  std::vector<Eigen::Vector3d> points() const {
    return test::distorted_sphere(test::fibonacci_sphere(500), 1.0, radius.asDiagonal(), centre);
  }
};

TEST_F(LqTest, PublishedAlgebraOfAppendixA) {
  const LqTerms t = lq_terms(points());
  // hx^2 + a hy^2 + b hz^2 + c hx + d hy + e hz + f = 0 for the axis-aligned ellipsoid:
  const double rx2 = radius.x() * radius.x(), ry2 = radius.y() * radius.y(),
               rz2 = radius.z() * radius.z();
  const double a = rx2 / ry2, b = rx2 / rz2;
  EXPECT_NEAR(t.teta[0], a, 1e-10);
  EXPECT_NEAR(t.teta[1], b, 1e-10);
  EXPECT_NEAR(t.teta[2], -2.0 * centre.x(), 1e-8);
  EXPECT_NEAR(t.teta[3], -2.0 * a * centre.y(), 1e-8);
  EXPECT_NEAR(t.teta[4], -2.0 * b * centre.z(), 1e-8);
  EXPECT_NEAR(t.teta[5], centre.x() * centre.x() + a * centre.y() * centre.y() +
                             b * centre.z() * centre.z() - rx2, 1e-6);
  EXPECT_LT((t.centre - centre).norm(), 1e-9);  // xc = -c/2, yc = -d/(2a), zc = -e/(2b)
  EXPECT_NEAR(t.radius_sq.x(), rx2, 1e-7);      // xrq (calibracao_lq %Eq6)
  EXPECT_NEAR(t.radius_sq.y(), ry2, 1e-7);      // yrq = xrq/a
  EXPECT_NEAR(t.radius_sq.z(), rz2, 1e-7);      // zrq = xrq/b
  EXPECT_NEAR(t.published_scale(0, 0), 1.0 / rx2, 1e-15);  // h_sc = diag(1/xrq, ...)
  EXPECT_NEAR(t.published_scale(2, 2), 1.0 / rz2, 1e-15);
}

TEST_F(LqTest, PublishedScaleDoesNotMakeASphereTheFixDoes) {
  const auto pts = points();
  const LqTerms t = lq_terms(pts);
  const RadialResidual published =
      radial_residual(pts, t.centre, t.published_scale,
                      1.0 / std::sqrt(t.radius_sq.mean()));  // any radius: shape is the issue
  EXPECT_GT(published.max_abs_percent, 10.0);
  const MagFitResult r = fit_mag_lq(pts);
  const double mean_r = radius.sum() / 3.0;
  EXPECT_NEAR(r.field_uT, mean_r, 1e-7);
  EXPECT_NEAR(r.soft_iron(0, 0), mean_r / radius.x(), 1e-9);
  EXPECT_NEAR(r.soft_iron(1, 1), mean_r / radius.y(), 1e-9);
  EXPECT_NEAR(r.soft_iron(2, 2), mean_r / radius.z(), 1e-9);
  EXPECT_LT(r.report.quality.at("residual_rms_percent"), 1e-7);
  EXPECT_TRUE(r.report.passed());
}

}  // namespace
}  // namespace bbx::calib
