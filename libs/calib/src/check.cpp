#include <bbx/calib/check.hpp>

#include <algorithm>

#include <fmt/format.h>

#include <bbx/calib/accel_fit.hpp>
#include <bbx/calib/gate.hpp>
#include <bbx/calib/mag_quality.hpp>
#include <bbx/calib/static_detector.hpp>

#include "static_poses.hpp"

namespace bbx::calib {

std::vector<std::string> CheckParams::validate() const {
  std::vector<std::string> r;
  if (!(gravity_mps2 > 0.0)) r.emplace_back("gravity_mps2 must be > 0");
  if (!(accel_residual_max_mg > 0.0)) r.emplace_back("accel_residual_max_mg must be > 0");
  if (!(gyro_static_rate_max_dps > 0.0)) r.emplace_back("gyro_static_rate_max_dps must be > 0");
  if (!(mag_residual_max_percent > 0.0)) r.emplace_back("mag_residual_max_percent must be > 0");
  return r;
}

CommandResult check_command(const SampleInput& in, const Calibration& c,
                            const std::string& calib_name, const CheckParams& p) {
  CommandResult out;
  auto& j = out.json;
  j["input_path"] = in.path;
  j["input_sha256"] = in.sha256;
  j["calibration"] = calib_name;
  std::vector<Gate> gates;
  std::string& text = out.text;
  text = fmt::format("bbx-calib check {} with {}\n", in.path, calib_name);
  if (in.table.has_accel) {
    const auto poses = static_pose_means(in);
    const auto before = accel_norm_error(poses, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(),
                                         p.gravity_mps2);
    const auto after = accel_norm_error(poses, c.accel.offset_mps2, c.accel.matrix, p.gravity_mps2);
    j["accel"] = {{"static_poses", poses.size()},
                  {"norm_error_rms_before_mg", before.rms_mg},
                  {"norm_error_rms_after_mg", after.rms_mg},
                  {"norm_error_max_after_mg", after.max_abs_mg}};
    text += fmt::format("  accel: {} static intervals, |a|-g rms {:.2f} mg before, {:.2f} mg after "
                        "(max {:.2f} mg)\n", poses.size(), before.rms_mg, after.rms_mg, after.max_abs_mg);
    if (!poses.empty())
      gates.push_back(gate_at_most("check.accel.residual", after.rms_mg, p.accel_residual_max_mg,
                                   "mg", "recalibrate the accelerometer"));
  }
  if (in.table.has_gyro) {
    const auto g = gyro_of(in);
    const auto a = in.table.has_accel ? accel_of(in) : g;
    const auto det = detect_static_intervals(g, a);
    double worst = 0.0;
    for (const auto& iv : det.intervals)
      worst = std::max(worst, (iv.gyro_mean_rads - c.gyro.bias_rads).cwiseAbs().maxCoeff() /
                                  imu::rad_per_deg);
    j["gyro"] = {{"static_intervals", det.intervals.size()}, {"static_rate_max_abs_dps", worst}};
    text += fmt::format("  gyro: {} static intervals, corrected rate max {:.4f} dps\n",
                        det.intervals.size(), worst);
    if (!det.intervals.empty())
      gates.push_back(gate_at_most("check.gyro.static_rate", worst, p.gyro_static_rate_max_dps,
                                   "dps", "the gyro bias moved: recalibrate it"));
  }
  if (in.table.has_mag) {
    const auto h = mag_of(in);
    std::vector<Eigen::Vector3d> corr;
    double mean = 0.0;
    for (const auto& x : h) {
      corr.push_back(c.mag.soft_iron * (x - c.mag.hard_iron_uT));
      mean += corr.back().norm();
    }
    mean /= std::max<double>(1.0, static_cast<double>(h.size()));
    const double field = c.mag.field_uT.value_or(mean);
    const auto res = radial_residual(h, c.mag.hard_iron_uT, c.mag.soft_iron, field);
    const double cov = sphere_coverage(corr);
    j["mag"] = {{"samples", h.size()}, {"field_uT", field}, {"mean_corrected_uT", mean},
                {"residual_rms_percent", res.rms_percent}, {"coverage_fraction", cov}};
    text += fmt::format("  mag: {} samples, |corrected| mean {:.3f} uT vs field {:.3f} uT, residual "
                        "{:.2f} % rms, coverage {:.2f}\n", h.size(), mean, field, res.rms_percent, cov);
    if (!h.empty())
      gates.push_back(gate_at_most("check.mag.residual", res.rms_percent, p.mag_residual_max_percent,
                                   "%", "the magnetic environment changed: recalibrate the magnetometer"));
  }
  nlohmann::ordered_json ga = nlohmann::ordered_json::array();
  for (const auto& g : gates) {
    ga.push_back({{"name", g.name}, {"passed", g.passed}, {"value", g.value}, {"limit", g.limit}, {"unit", g.unit}});
    text += fmt::format("  gate {:<26} {} {:.4g} {} {:.4g} {}\n", g.name, g.passed ? "PASS" : "FAIL",
                        g.value, g.relation, g.limit, g.unit);
  }
  j["gates"] = ga;
  j["passed"] = all_passed(gates);
  out.verdict = all_passed(gates) ? io::ExitCode::ok : io::ExitCode::check_failed;
  return out;
}

}  // namespace bbx::calib
