// Ellipsoid fit (magcal-equivalent) on constructed ellipsoids, and the data-sufficiency gates.
#include <gtest/gtest.h>

#include <deque>

#include <ceres/ceres.h>

#include "cost_functions.hpp"
#include <bbx/calib/mag_fit.hpp>
#include <bbx/calib/mag_quality.hpp>
#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>

#include "constructed.hpp"

namespace bbx::calib {
namespace {

Eigen::Matrix3d soft_iron_W() {
  Eigen::Matrix3d W;
  W << 0.96, 0.02, -0.015, 0.02, 1.09, 0.01, -0.015, 0.01, 0.95;  // symmetric distortion
  return W;
}
const Eigen::Vector3d hard_iron{14.6, 17.1, -38.4};  // thesis 4.4 in uT (approx.)

TEST(MagEllipsoid, SymRecoversConstructedEllipsoidExactly) {
  const auto pts = test::distorted_sphere(test::fibonacci_sphere(2000), 30.0, soft_iron_W(), hard_iron);
  const MagFitResult r = fit_mag_ellipsoid(pts, "sym");
  EXPECT_TRUE(r.report.passed());
  EXPECT_LT((r.hard_iron_uT - hard_iron).norm(), 1e-8);
  const Eigen::Matrix3d A = test::sym_correction_truth(soft_iron_W());
  EXPECT_LT((r.soft_iron - A).norm(), 1e-9);
  EXPECT_NEAR(r.soft_iron.determinant(), 1.0, 1e-12);
  // field = geometric-mean radius = 30 * det(W)^(1/3)
  EXPECT_NEAR(r.field_uT, 30.0 * std::cbrt(soft_iron_W().determinant()), 1e-8);
  EXPECT_LT(r.report.quality.at("residual_rms_percent"), 1e-8);
}

TEST(MagEllipsoid, EyeAndDiagShapes) {
  const auto sphere = test::distorted_sphere(test::fibonacci_sphere(800), 40.0,
                                             Eigen::Matrix3d::Identity(), hard_iron);
  const MagFitResult e = fit_mag_ellipsoid(sphere, "eye");
  EXPECT_LT((e.hard_iron_uT - hard_iron).norm(), 1e-9);
  EXPECT_NEAR(e.field_uT, 40.0, 1e-9);
  EXPECT_LT((e.soft_iron - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  const Eigen::Matrix3d D = Eigen::Vector3d(0.9, 1.1, 1.0).asDiagonal();
  const auto ell = test::distorted_sphere(test::fibonacci_sphere(800), 40.0, D, hard_iron);
  const MagFitResult d = fit_mag_ellipsoid(ell, "diag");
  EXPECT_LT((d.hard_iron_uT - hard_iron).norm(), 1e-8);
  EXPECT_LT((d.soft_iron - test::sym_correction_truth(D)).norm(), 1e-9);
}

TEST(MagEllipsoid, AutoChoosesTheSimplestAdequateShape) {
  const Eigen::Matrix3d D = Eigen::Vector3d(0.9, 1.1, 1.0).asDiagonal();
  const auto sphere = test::distorted_sphere(test::fibonacci_sphere(3000), 40.0,
                                             Eigen::Matrix3d::Identity(), hard_iron, 0.3, 11);
  EXPECT_EQ(fit_mag_ellipsoid(sphere, "auto").report.model, "eye");
  const auto diag = test::distorted_sphere(test::fibonacci_sphere(3000), 40.0, D, hard_iron, 0.3, 12);
  EXPECT_EQ(fit_mag_ellipsoid(diag, "auto").report.model, "diag");
  const auto sym = test::distorted_sphere(test::fibonacci_sphere(3000), 40.0, soft_iron_W(),
                                          hard_iron, 0.3, 13);
  EXPECT_EQ(fit_mag_ellipsoid(sym, "auto").report.model, "sym");
}

TEST(EllipsoidCost, CompressedFormGivesTheSameLmSolutionAsTheFullResidual) {
  // Oracle: Ceres on the N-residual cost and on its (m+1)-residual compressed form, same start.
  const auto pts = test::distorted_sphere(test::fibonacci_sphere(3000), 1.0, soft_iron_W(),
                                          Eigen::Vector3d(0.1, -0.2, 0.05), 0.02, 3);
  auto solve = [&](bool compressed) {
    std::vector<double> p{0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0};
    const cost::EllipsoidRadialCost full(pts, cost::EllipsoidShape::sym);
    ceres::Problem problem;
    if (compressed) {
      problem.AddResidualBlock(new cost::EllipsoidRadialNormalCost(full), nullptr, p.data());
    } else {
      problem.AddResidualBlock(new cost::EllipsoidRadialCost(pts, cost::EllipsoidShape::sym),
                               nullptr, p.data());
    }
    ceres::Solver::Options o;
    o.linear_solver_type = ceres::DENSE_QR;
    o.function_tolerance = 1e-14;
    o.parameter_tolerance = 1e-14;
    o.logging_type = ceres::SILENT;
    ceres::Solver::Summary s;
    ceres::Solve(o, &problem, &s);
    EXPECT_TRUE(s.IsSolutionUsable());
    return std::make_pair(p, s.final_cost);
  };
  const auto [pa, ca] = solve(false);
  const auto [pb, cb] = solve(true);
  for (std::size_t i = 0; i < pa.size(); ++i) EXPECT_NEAR(pa[i], pb[i], 1e-9) << i;
  EXPECT_NEAR(ca, cb, 1e-12 * ca);
}

TEST(EllipsoidCost, PerPointResidualsGiveTheSameLmSolutionAsTheFullResidual) {
  // Oracle: the plain N-residual block; the per-point blocks (the shape that takes a loss) must
  // reach the same least-squares solution from the same start.
  const auto pts = test::distorted_sphere(test::fibonacci_sphere(3000), 1.0, soft_iron_W(),
                                          Eigen::Vector3d(0.1, -0.2, 0.05), 0.02, 3);
  const cost::EllipsoidRadialCost full(pts, cost::EllipsoidShape::sym);
  auto solve = [&](bool per_point) {
    std::vector<double> p{0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0};
    std::deque<cost::EllipsoidPointCost> costs;
    ceres::Problem::Options po;
    po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(po);
    if (per_point) {
      for (std::size_t i = 0; i < pts.size(); ++i) {
        problem.AddResidualBlock(&costs.emplace_back(full, i), nullptr, p.data());
      }
    } else {
      problem.AddResidualBlock(const_cast<cost::EllipsoidRadialCost*>(&full), nullptr, p.data());
    }
    ceres::Solver::Options o;
    o.linear_solver_type = ceres::DENSE_QR;
    o.function_tolerance = 1e-14;
    o.parameter_tolerance = 1e-14;
    o.logging_type = ceres::SILENT;
    ceres::Solver::Summary s;
    ceres::Solve(o, &problem, &s);
    EXPECT_TRUE(s.IsSolutionUsable());
    return std::make_pair(p, s.final_cost);
  };
  const auto [pa, ca] = solve(false);
  const auto [pb, cb] = solve(true);
  for (std::size_t i = 0; i < pa.size(); ++i) EXPECT_NEAR(pa[i], pb[i], 1e-9) << i;
  EXPECT_NEAR(ca, cb, 1e-9 * ca);
}

TEST(MagEllipsoid, RobustLossResistsDisturbedSamples) {
  // 3 % of the samples disturbed by a passing magnet (+40 % of the field along one direction):
  // least squares is pulled towards them, a Huber or Cauchy loss much less.
  auto pts = test::distorted_sphere(test::fibonacci_sphere(4000), 30.0, soft_iron_W(), hard_iron,
                                    0.2, 21);
  for (std::size_t i = 0; i < pts.size(); i += 33) pts[i] += Eigen::Vector3d(12.0, 0.0, 0.0);
  MagFitParams plain;
  plain.max_residual_percent = 100.0;
  const double e_plain = (fit_mag_ellipsoid(pts, "sym", plain).hard_iron_uT - hard_iron).norm();
  for (const char* loss : {"huber", "cauchy"}) {
    MagFitParams robust = plain;
    robust.robust_loss = loss;
    const MagFitResult r = fit_mag_ellipsoid(pts, "sym", robust);
    const double e = (r.hard_iron_uT - hard_iron).norm();
    EXPECT_LT(e, 0.5 * e_plain) << loss << ": " << e << " uT vs " << e_plain << " uT";
    EXPECT_LT(e, 0.3) << loss;
  }
  MagFitParams bad;
  bad.robust_loss = "tukey";
  EXPECT_THROW((void)fit_mag_ellipsoid(pts, "sym", bad), std::invalid_argument);
}

TEST(MagQuality, CoverageOfFullSphereCapAndCircle) {
  const auto full = test::fibonacci_sphere(5000);
  EXPECT_DOUBLE_EQ(sphere_coverage(full), 1.0);
  std::vector<Eigen::Vector3d> cap;  // within 60 deg of +z: area fraction (1 - cos 60)/2 = 0.25
  for (const auto& u : full) {
    if (u.z() >= 0.5) cap.push_back(u);
  }
  EXPECT_NEAR(sphere_coverage(cap), 0.25, 1e-12);  // band edges fall on z = 0.5 exactly
  std::vector<Eigen::Vector3d> circle;
  for (int i = 0; i < 360; ++i) {
    const double a = i * imu::rad_per_deg;
    circle.emplace_back(std::cos(a), std::sin(a), 0.0);
  }
  EXPECT_LT(planarity_ratio(circle), 1e-12);
  EXPECT_NEAR(planarity_ratio(full), 1.0, 0.02);
}

TEST(MagEllipsoid, PlanarDataAreRefusedByThePlanarityGate) {
  std::vector<Eigen::Vector3d> circle;
  for (int i = 0; i < 2000; ++i) {
    const double a = i * 0.01;
    circle.emplace_back(Eigen::Vector3d(22.0 * std::cos(a), 22.0 * std::sin(a), -10.0) + hard_iron);
  }
  const MagFitResult r = fit_mag_ellipsoid(circle, "sym");
  EXPECT_FALSE(r.report.passed());
  bool planarity = false;
  for (const auto& g : failed_gates(r.report.gates)) planarity = planarity || g.name == "mag.planarity";
  EXPECT_TRUE(planarity);
  // The 2-D fit handles it: hard iron in the plane (z component unobservable -> 0).
  const MagFitResult h = fit_mag_2d(circle);
  EXPECT_TRUE(h.report.passed());
  EXPECT_EQ(h.report.model, "2d_horizontal");
  EXPECT_NEAR(h.hard_iron_uT.x(), hard_iron.x(), 1e-8);
  EXPECT_NEAR(h.hard_iron_uT.y(), hard_iron.y(), 1e-8);
  EXPECT_NEAR(h.hard_iron_uT.z(), 0.0, 1e-8);
  EXPECT_NEAR(h.field_uT, 22.0, 1e-8);
}

}  // namespace
}  // namespace bbx::calib
