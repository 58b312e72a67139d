// 2-D horizontal hard/soft-iron fit for car-like data (issue 4): when the sensor only turns about
// one axis, the raw points lie on an ellipse in a plane; a conic fit in that plane recovers the
// in-plane hard iron and soft iron, which is what heading needs. The component along the plane
// normal is not observable and is left uncorrected (hard iron 0, scale 1 along the normal).
#include <bbx/calib/mag_fit.hpp>

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <bbx/calib/mag_quality.hpp>

namespace bbx::calib {

MagFitResult fit_mag_2d(std::span<const Eigen::Vector3d> points_uT, const MagFitParams& params) {
  if (const auto errors = params.validate(); !errors.empty()) {
    throw std::invalid_argument("MagFitParams: " + errors.front());
  }
  if (points_uT.size() < 10) throw std::invalid_argument("2-D fit needs >= 10 points");
  const double n = static_cast<double>(points_uT.size());
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& h : points_uT) mean += h;
  mean /= n;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& h : points_uT) cov += (h - mean) * (h - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pes(cov / n);
  const Eigen::Vector3d normal = pes.eigenvectors().col(0);  // smallest spread
  Eigen::Matrix<double, 3, 2> E;
  E.col(0) = pes.eigenvectors().col(2);
  E.col(1) = pes.eigenvectors().col(1);

  std::vector<Eigen::Vector2d> p;
  p.reserve(points_uT.size());
  double ss = 0.0;
  for (const auto& h : points_uT) {
    p.emplace_back(E.transpose() * (h - mean));
    ss += p.back().squaredNorm();
  }
  const double s = std::sqrt(ss / n);
  if (!(s > 0.0)) throw std::invalid_argument("magnetometer data have no spread");

  MagFitResult r;
  r.report.method = "2d";
  r.report.model = "2d_horizontal";
  r.report.notes.emplace_back(
      "2-D horizontal fit: corrects only the components in the plane of rotation (heading); the "
      "component along the plane normal is not calibrated and field_uT is the horizontal "
      "intensity");
  auto& q = r.report.quality;
  auto& g = r.report.gates;

  // Conic u^2 t0 + v^2 t1 + 2uv t2 + u t3 + v t4 = 1 on the scaled plane coordinates.
  Eigen::Matrix<double, 5, 5> N = Eigen::Matrix<double, 5, 5>::Zero();
  Eigen::Matrix<double, 5, 1> rhs = Eigen::Matrix<double, 5, 1>::Zero();
  for (const auto& pi : p) {
    const Eigen::Vector2d x = pi / s;
    Eigen::Matrix<double, 5, 1> row;
    row << x.x() * x.x(), x.y() * x.y(), 2.0 * x.x() * x.y(), x.x(), x.y();
    N += row * row.transpose();
    rhs += row;
  }
  const Eigen::LDLT<Eigen::Matrix<double, 5, 5>> ldlt(N);
  bool ok = ldlt.info() == Eigen::Success;
  Eigen::Matrix2d Q = Eigen::Matrix2d::Identity();
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  double kk = 0.0;
  if (ok) {
    const Eigen::Matrix<double, 5, 1> t = ldlt.solve(rhs);
    Q << t[0], t[2], t[2], t[1];
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> qes(Q);
    ok = qes.eigenvalues()[0] > 0.0;
    if (ok) {
      c = -0.5 * Q.ldlt().solve(Eigen::Vector2d(t[3], t[4]));
      kk = 1.0 + c.dot(Q * c);
      ok = kk > 0.0;
    }
  }
  g.push_back(gate_true("mag.2d.ellipse", ok,
                        "the data do not form an ellipse: turn the vehicle through full circles"));
  if (!ok) {
    r.field_uT = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> res(Q / kk);
  const Eigen::Matrix2d A = res.eigenvectors() * res.eigenvalues().cwiseSqrt().asDiagonal() *
                            res.eigenvectors().transpose() / s;  // per uT
  const Eigen::Vector2d centre_uT = s * c;
  r.field_uT = 1.0 / std::sqrt(A.determinant());
  const Eigen::Matrix2d S = A * r.field_uT;  // det 1
  const Eigen::Vector3d centre3 = mean + E * centre_uT;
  r.hard_iron_uT = centre3 - normal * normal.dot(centre3);
  r.soft_iron = E * S * E.transpose() + normal * normal.transpose();

  std::vector<Eigen::Vector2d> corrected;
  corrected.reserve(p.size());
  double rss = 0.0;
  for (const auto& pi : p) {
    corrected.emplace_back(S * (pi - centre_uT));
    const double d = corrected.back().norm() - r.field_uT;
    rss += d * d;
  }
  const double rms_pct = std::sqrt(rss / n) / r.field_uT * 100.0;
  const double hcov = heading_coverage(corrected);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> ses(S);
  const double ratio = ses.eigenvalues()[1] / ses.eigenvalues()[0];
  q["samples"] = n;
  q["planarity_ratio"] = planarity_ratio(points_uT);
  q["heading_coverage_fraction"] = hcov;
  q["residual_rms_percent"] = rms_pct;
  q["horizontal_field_uT"] = r.field_uT;
  q["field_uT"] = r.field_uT;
  q["hard_iron_max_abs_uT"] = r.hard_iron_uT.cwiseAbs().maxCoeff();
  q["soft_iron_eigen_ratio"] = ratio;
  q["plane_normal_x"] = normal.x();
  q["plane_normal_y"] = normal.y();
  q["plane_normal_z"] = normal.z();
  g.push_back(gate_at_least("mag.samples", n, static_cast<double>(params.min_samples), "samples",
                            "record more samples while turning"));
  g.push_back(gate_at_least("mag.2d.heading_coverage", hcov, params.min_heading_coverage,
                            "fraction", "turn the vehicle (or sensor) through at least one full "
                                        "circle, slowly"));
  g.push_back(gate_at_most("mag.residual", rms_pct, params.max_residual_percent, "%",
                           "the horizontal field is not constant: tilt changed or iron moved"));
  g.push_back(Gate{"mag.2d.horizontal_field_plausible", r.field_uT, params.min_horizontal_field_uT,
                   fmt::format("in [{:g}, {:g}]", params.min_horizontal_field_uT, params.max_field_uT),
                   "uT",
                   r.field_uT >= params.min_horizontal_field_uT && r.field_uT <= params.max_field_uT,
                   "horizontal field implausible: check units and nearby iron"});
  g.push_back(gate_at_most("mag.hard_iron_bounded", r.hard_iron_uT.cwiseAbs().maxCoeff(),
                           params.max_hard_iron_uT, "uT",
                           "hard iron implausibly large: a magnet or ferrous part is too close"));
  g.push_back(gate_at_most("mag.soft_iron_eigen_ratio", ratio, params.max_eigen_ratio, "",
                           "soft iron implausibly anisotropic"));
  return r;
}

}  // namespace bbx::calib
