// Min/max hard- and soft-iron calibration, thesis 2.22, thesis 2.23, thesis 2.24, thesis 2.25
// (Appendix A,
// calibracao_simples), and the gates shared by all 3-D magnetometer fits.
#include <bbx/calib/mag_fit.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include <bbx/calib/mag_quality.hpp>

namespace bbx::calib {

std::vector<std::string> MagFitParams::validate() const {
  std::vector<std::string> errors;
  if (expected_field_uT && !(*expected_field_uT > 0.0)) errors.emplace_back("expected_field_uT <= 0");
  if (!(expected_field_factor > 1.0)) errors.emplace_back("expected_field_factor must be > 1");
  if (!(min_field_uT > 0.0 && max_field_uT > min_field_uT)) errors.emplace_back("bad field range");
  if (!(max_eigen_ratio >= 1.0)) errors.emplace_back("max_eigen_ratio must be >= 1");
  if (!(min_coverage >= 0.0 && min_coverage <= 1.0)) errors.emplace_back("min_coverage not in [0,1]");
  if (min_samples < 10) errors.emplace_back("min_samples must be >= 10");
  if (robust_loss != "none" && robust_loss != "huber" && robust_loss != "cauchy") {
    errors.emplace_back("robust_loss must be none, huber or cauchy");
  }
  if (!(robust_loss_scale > 0.0 && robust_loss_scale <= 1.0)) {
    errors.emplace_back("robust_loss_scale not in (0, 1]");
  }
  return errors;
}

MinMax compute_min_max(std::span<const Eigen::Vector3d> points_uT) {
  MinMax m;
  if (points_uT.empty()) return m;
  m.min_uT = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  m.max_uT = -m.min_uT;
  for (const auto& p : points_uT) {
    m.min_uT = m.min_uT.cwiseMin(p);
    m.max_uT = m.max_uT.cwiseMax(p);
  }
  return m;
}

namespace {

void add_plausibility_gates(const MagFitParams& params, MagFitResult& r) {
  auto& q = r.report.quality;
  auto& g = r.report.gates;
  q["field_uT"] = r.field_uT;
  if (params.expected_field_uT) {
    const double ratio = r.field_uT / *params.expected_field_uT;
    const double dev = std::max(ratio, ratio > 0.0 ? 1.0 / ratio : std::numeric_limits<double>::infinity());
    q["field_ratio_to_expected"] = ratio;
    g.push_back(gate_at_most("mag.field_plausible", dev, params.expected_field_factor, "factor",
                             "fitted field differs from the expected field: check the data units "
                             "and for nearby iron or currents during the capture"));
  } else {
    const bool ok = r.field_uT >= params.min_field_uT && r.field_uT <= params.max_field_uT;
    g.push_back(Gate{"mag.field_plausible", r.field_uT, params.min_field_uT,
                     fmt::format("in [{:g}, {:g}]", params.min_field_uT, params.max_field_uT),
                     "uT", ok,
                     "fitted field outside the Earth's range: check units, or capture away from "
                     "iron and currents; pass the expected field if it is known"});
  }
  const double max_hi = r.hard_iron_uT.cwiseAbs().maxCoeff();
  q["hard_iron_max_abs_uT"] = max_hi;
  g.push_back(gate_at_most("mag.hard_iron_bounded", max_hi, params.max_hard_iron_uT, "uT",
                           "hard iron implausibly large: a magnet or ferrous part is too close"));
  const Eigen::Matrix3d sym = 0.5 * (r.soft_iron + r.soft_iron.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(sym);
  const Eigen::Vector3d ev = es.eigenvalues();
  const bool pd = ev[0] > 0.0 && std::isfinite(ev[0]);
  const double ratio = pd ? ev[2] / ev[0] : std::numeric_limits<double>::infinity();
  q["soft_iron_eigen_ratio"] = ratio;
  g.push_back(gate_true("mag.soft_iron_positive_definite", pd,
                        "the fit is not an ellipsoid: collect data over all orientations"));
  g.push_back(gate_at_most("mag.soft_iron_eigen_ratio", ratio, params.max_eigen_ratio, "",
                           "soft iron implausibly anisotropic: check for moving iron nearby or "
                           "collect data over all orientations"));
}

}  // namespace

void add_mag_gates(std::span<const Eigen::Vector3d> points_uT, const MagFitParams& params,
                   MagFitResult& r) {
  auto& q = r.report.quality;
  auto& g = r.report.gates;
  const double n = static_cast<double>(points_uT.size());
  q["samples"] = n;
  g.push_back(gate_at_least("mag.samples", n, static_cast<double>(params.min_samples), "samples",
                            "record more samples while rotating the sensor"));
  const double planar = planarity_ratio(points_uT);
  q["planarity_ratio"] = planar;
  g.push_back(gate_at_least(
      "mag.planarity", planar, params.min_planarity, "",
      "the data lie near one plane (rotation about one axis only, e.g. a car on level ground): "
      "a 3-D fit is not possible. Rotate the sensor through all orientations, or use the 2-D "
      "horizontal fit (--method 2d) for heading only"));
  const double cov = sphere_coverage(points_uT, r.hard_iron_uT, r.soft_iron);
  q["coverage_fraction"] = cov;
  g.push_back(gate_at_least("mag.coverage", cov, params.min_coverage, "fraction",
                            "too few field directions were seen: rotate the sensor slowly "
                            "through all orientations (roll it over, figure-eights) until the "
                            "coverage is above the limit"));
  const RadialResidual res = radial_residual(points_uT, r.hard_iron_uT, r.soft_iron, r.field_uT);
  q["residual_rms_uT"] = res.rms_uT;
  q["residual_rms_percent"] = res.rms_percent;
  q["residual_max_percent"] = res.max_abs_percent;
  g.push_back(gate_at_most("mag.residual", res.rms_percent, params.max_residual_percent, "%",
                           "the corrected field is not constant: the sensor moved near iron or "
                           "currents, or the model is too simple (try --method sym)"));
  add_plausibility_gates(params, r);
}

MagFitResult fit_mag_minmax(const MinMax& e, const MagFitParams& params) {
  if (const auto errors = params.validate(); !errors.empty()) {
    throw std::invalid_argument("MagFitParams: " + errors.front());
  }
  MagFitResult r;
  r.hard_iron_uT = (e.max_uT + e.min_uT) / 2.0;               // thesis 2.22
  const Eigen::Vector3d delta = (e.max_uT - e.min_uT) / 2.0;  // thesis 2.24
  const double avg = delta.sum() / 3.0;                        // thesis 2.25
  r.soft_iron = Eigen::Matrix3d::Zero();
  for (int k = 0; k < 3; ++k) r.soft_iron(k, k) = avg / delta[k];  // thesis 2.23
  r.field_uT = avg;
  r.report.method = "minmax";
  r.report.model = "diag";
  r.report.gates.push_back(gate_true("mag.minmax.ranges_positive", delta.minCoeff() > 0.0,
                                     "an axis has no range: rotate the sensor about all axes"));
  add_plausibility_gates(params, r);
  return r;
}

MagFitResult fit_mag_minmax(std::span<const Eigen::Vector3d> points_uT,
                            const MagFitParams& params) {
  MagFitResult r = fit_mag_minmax(compute_min_max(points_uT), params);
  r.report.gates.clear();
  r.report.quality.clear();
  r.report.gates.push_back(gate_true("mag.minmax.ranges_positive",
                                     (r.field_uT > 0.0) && r.soft_iron.diagonal().allFinite(),
                                     "an axis has no range: rotate the sensor about all axes"));
  r.report.notes.emplace_back("min/max uses only the six extreme samples: one outlier moves it");
  add_mag_gates(points_uT, params, r);
  return r;
}

}  // namespace bbx::calib
