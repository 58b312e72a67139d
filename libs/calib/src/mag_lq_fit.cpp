// Axis-aligned least-squares magnetometer fit of Appendix A (`calibracao_lq`), with the scale
// step fixed. The algebra is the published one; only the last line differs.
#include <bbx/calib/mag_fit.hpp>

#include <cmath>
#include <stdexcept>

#include <Eigen/QR>

namespace bbx::calib {

LqTerms lq_terms(std::span<const Eigen::Vector3d> points) {
  const auto n = static_cast<Eigen::Index>(points.size());
  if (n < 6) throw std::invalid_argument("calibracao_lq: needs at least 6 points");
  Eigen::MatrixXd psi(n, 6);
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d& h = points[static_cast<std::size_t>(i)];
    y[i] = -h.x() * h.x();
    psi.row(i) << h.y() * h.y(), h.z() * h.z(), h.x(), h.y(), h.z(), 1.0;
  }
  // TETA = inv(PSI'PSI) PSI' Y, computed with a rank-revealing QR of PSI (the same least-squares
  // solution, without squaring the condition number).
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(psi);
  if (qr.rank() < 6) throw std::invalid_argument("calibracao_lq: PSI is rank deficient");
  LqTerms t;
  t.teta = qr.solve(y);
  const double a = t.teta[0], b = t.teta[1], c = t.teta[2], d = t.teta[3], e = t.teta[4],
               f = t.teta[5];
  const double xc = -c / 2.0;        // calibracao_lq %Eq3
  const double yc = -d / (2.0 * a);  // %Eq1, %Eq4
  const double zc = -e / (2.0 * b);  // %Eq5, %Eq2
  const double xrq = (xc * xc + a * yc * yc + b * zc * zc) - f;  // %Eq6
  t.centre << xc, yc, zc;
  t.radius_sq << xrq, xrq / a, xrq / b;
  t.published_scale = Eigen::Matrix3d::Zero();
  for (int k = 0; k < 3; ++k) t.published_scale(k, k) = 1.0 / t.radius_sq[k];
  return t;
}

MagFitResult fit_mag_lq(std::span<const Eigen::Vector3d> points_uT, const MagFitParams& params) {
  if (const auto errors = params.validate(); !errors.empty()) {
    throw std::invalid_argument("MagFitParams: " + errors.front());
  }
  const LqTerms t = lq_terms(points_uT);
  MagFitResult r;
  r.report.method = "lq";
  r.report.model = "diag";
  r.hard_iron_uT = t.centre;
  const bool positive = (t.radius_sq.array() > 0.0).all() && t.radius_sq.allFinite();
  r.report.gates.push_back(gate_true("mag.lq.radii_positive", positive,
                                     "the fit is not an ellipsoid: collect data over all "
                                     "orientations"));
  if (positive) {
    // The fix: the published h_sc = diag(1/r^2) does not make |corrected| constant; the
    // axis-aligned ellipsoid maps onto a sphere of radius mean(r) with scale mean(r)/r_k.
    const Eigen::Vector3d radius = t.radius_sq.cwiseSqrt();
    const double mean_r = radius.sum() / 3.0;
    r.soft_iron = Eigen::Matrix3d::Zero();
    for (int k = 0; k < 3; ++k) r.soft_iron(k, k) = mean_r / radius[k];
    r.field_uT = mean_r;
  }
  r.report.notes.emplace_back(
      "Appendix A calibracao_lq with the scale fixed: mean(r)/r_k instead of the published 1/r_k^2");
  add_mag_gates(points_uT, params, r);
  return r;
}

}  // namespace bbx::calib
