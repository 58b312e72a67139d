#include <bbx/calib/report_text.hpp>

#include <cmath>

#include <fmt/format.h>

namespace bbx::calib {

namespace {
std::string v3(const Eigen::Vector3d& v, const char* fmtstr = "{:+.6g}") {
  return fmt::format("[{}, {}, {}]", fmt::format(fmt::runtime(fmtstr), v[0]),
                     fmt::format(fmt::runtime(fmtstr), v[1]), fmt::format(fmt::runtime(fmtstr), v[2]));
}
std::string m3(const Eigen::Matrix3d& m) {
  std::string s;
  for (int r = 0; r < 3; ++r) {
    s += fmt::format("      [{:+.6f}, {:+.6f}, {:+.6f}]\n", m(r, 0), m(r, 1), m(r, 2));
  }
  return s;
}
std::string limits(const AxisVerdict& v) {
  const std::string lo = std::isfinite(v.lower) ? fmt::format("{:g} {}", v.lower, v.lower_inclusive ? "<=" : "<") : "";
  const std::string hi = std::isfinite(v.upper) ? fmt::format("{} {:g}", v.upper_inclusive ? "<=" : "<", v.upper) : "";
  return fmt::format("{}x{}", lo, hi);
}
std::string verdicts(const std::vector<AxisVerdict>& vs) {
  std::string s;
  for (const auto& v : vs) {
    s += fmt::format("    {:<3} crit {:<2} {:>10.3f} {:<5}  limits {:<22} {}  {}\n", v.axis,
                     v.criterion.substr(0, 2), v.measured, v.unit, limits(v),
                     v.passed ? "PASS" : "FAIL", v.detail);
  }
  return s;
}
}  // namespace

std::string format_report(const std::string& title, const FitReport& r) {
  std::string s = fmt::format("  {}: method {}, model {}\n", title, r.method, r.model);
  for (const auto& [k, v] : r.quality) s += fmt::format("    {:<34} {:.6g}\n", k, v);
  for (const auto& g : r.gates) {
    const std::string lim = g.relation.rfind("in", 0) == 0 ? "" : fmt::format(" {:.6g}", g.limit);
    s += fmt::format("    gate {:<34} {} {:.6g} {}{} {}\n", g.name, g.passed ? "PASS" : "FAIL",
                     g.value, g.relation, lim, g.unit);
    if (!g.passed) s += fmt::format("         -> {}\n", g.advice);
  }
  for (const auto& n : r.notes) s += fmt::format("    note: {}\n", n);
  return s;
}

std::string format_calibration(const Calibration& c) {
  std::string s;
  if (c.gyro.calibrated) {
    s += format_report("gyro", c.gyro.report);
    s += fmt::format("    bias_rads {}  ({} dps)\n", v3(c.gyro.bias_rads),
                     v3(c.gyro.bias_rads * 180.0 / 3.14159265358979323846, "{:+.4f}"));
  }
  if (c.accel.calibrated) {
    s += format_report("accel", c.accel.report);
    s += fmt::format("    offset_mps2 {}\n    matrix\n{}", v3(c.accel.offset_mps2), m3(c.accel.matrix));
  }
  if (c.mag.calibrated) {
    s += format_report("mag", c.mag.report);
    s += fmt::format("    hard_iron_uT {}\n    soft_iron\n{}    field_uT {}\n", v3(c.mag.hard_iron_uT),
                     m3(c.mag.soft_iron),
                     c.mag.field_uT ? fmt::format("{:.4f}", *c.mag.field_uT) : std::string("unknown"));
  }
  return s;
}

std::string format_imu_self_test(const ImuSelfTestResult& r) {
  return fmt::format("  IMU self-test (AN-MPU-9250A-03 criteria A/B/C): {}\n{}",
                     r.passed ? "PASS" : "FAIL", verdicts(r.verdicts));
}

std::string format_mag_self_test(const MagSelfTestResult& r) {
  std::string s = fmt::format("  AK8963 self-test (datasheet limits, thesis Table 2.2): {}\n{}",
                              r.passed ? "PASS" : "FAIL", verdicts(r.verdicts));
  if (!r.note.empty()) s += fmt::format("    note: {}\n", r.note);
  return s;
}

std::string format_drift(const DriftResult& r) {
  std::string s = fmt::format(
      "  drift (power-on vs factory): {}\n    gyro change dps {}\n    accel change mg {}  |a| change "
      "{:+.1f} mg, pose angle {:.1f} deg\n",
      r.recalibration_needed ? "RECALIBRATION NEEDED" : "ok", v3(r.gyro_change_dps, "{:+.3f}"),
      v3(r.accel_change_mg, "{:+.1f}"), r.accel_norm_change_mg, r.pose_angle_deg);
  for (const auto& x : r.reasons) s += fmt::format("    - {}\n", x);
  return s;
}

}  // namespace bbx::calib
