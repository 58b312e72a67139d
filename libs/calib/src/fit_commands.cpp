// gyro / accel / mag subcommands: samples -> fit -> calibration section (docs/calibration-file.md).
#include <bbx/calib/command.hpp>

#include <chrono>
#include <ctime>

#include <fmt/format.h>

#include <bbx/calib/accel_fit.hpp>
#include <bbx/calib/gyro_fit.hpp>
#include <bbx/calib/mag_fit.hpp>
#include <bbx/calib/report_text.hpp>
#include <bbx/calib/static_detector.hpp>
#include <bbx/version.hpp>

#include "static_poses.hpp"

namespace bbx::calib {

namespace {

std::string now_utc() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

[[noreturn]] void invalid(const std::string& what) { throw io::Failure(io::ExitCode::invalid, what); }

void set_input(Calibration& c, const SampleInput& in) {
  c.provenance.input_path = in.path;
  c.provenance.input_sha256 = in.sha256;
}

CommandResult result_of(const char* title, Calibration c, const FitReport& r) {
  CommandResult out;
  out.text = std::string("bbx-calib ") + title + "\n" + format_calibration(c);
  out.gates_passed = r.passed();
  out.failed_gates = failed_gate_names(r);
  out.calibration = std::move(c);
  return out;
}

}  // namespace

std::string failed_gate_names(const FitReport& r) {
  std::string s;
  for (const auto& g : failed_gates(r.gates)) s += (s.empty() ? "" : ", ") + g.name;
  return s;
}

Calibration start_calibration(const StartParams& p) {
  Calibration c = p.base.value_or(Calibration{});
  c.provenance = Provenance{};
  c.provenance.tool = "bbx-calib";
  c.provenance.tool_version = bbx::version_string;
  c.provenance.git_hash = bbx::git_hash;
  c.provenance.created_utc = p.created_utc.empty() ? now_utc() : p.created_utc;
  c.provenance.command = p.command;
  c.provenance.forced = p.forced;
  return c;
}

CommandResult gyro_command(const SampleInput& in, Calibration c, const FitCommandParams& p) {
  if (!in.table.has_gyro) invalid(in.path + ": no gyro samples/columns");
  const auto g = gyro_of(in);
  const auto a = in.table.has_accel ? accel_of(in) : std::vector<Eigen::Vector3d>{};
  GyroBiasResult r;
  if (p.method == "mean") {
    r = fit_gyro_bias(g, a);
  } else if (p.method == "static-intervals") {
    r = fit_gyro_bias_static_intervals(g, a);
  } else {
    throw io::Failure(io::ExitCode::usage, "gyro --method must be mean or static-intervals");
  }
  set_input(c, in);
  c.gyro.calibrated = true;
  c.gyro.bias_rads = r.bias_rads;
  c.gyro.report = r.report;
  return result_of("gyro", std::move(c), r.report);
}

CommandResult accel_command(const SampleInput& in, Calibration c, const FitCommandParams& p) {
  if (!in.table.has_accel) invalid(in.path + ": no accel samples/columns");
  AccelFitParams fp;
  fp.gravity_mps2 = p.gravity_mps2;
  const auto poses = static_pose_means(in);
  AccelFitResult r;
  if (p.method == "six-point") {
    const auto six = six_point_from_poses(poses);
    if (!six) {
      CommandResult out;
      out.gates_passed = false;
      out.failed_gates = fmt::format(
          "accel.six_point.poses (the capture lacks one of the six axis-up/axis-down static "
          "poses; {} static poses found)",
          poses.size());
      return out;
    }
    r = fit_accel_six_point(*six, fp);
  } else if (p.method == "lsq" || p.method == "axis" || p.method == "misalignment") {
    fp.model = p.method == "lsq" ? "auto" : p.method;
    r = fit_accel_lsq(poses, fp);
  } else {
    throw io::Failure(io::ExitCode::usage,
                      "accel --method must be six-point, lsq, axis or misalignment");
  }
  r.report.quality["static_poses"] = static_cast<double>(poses.size());
  set_input(c, in);
  c.accel.calibrated = true;
  c.accel.offset_mps2 = r.offset_mps2;
  c.accel.matrix = r.matrix;
  c.accel.report = r.report;
  return result_of("accel", std::move(c), r.report);
}

MagFitParams mag_fit_params(const FitCommandParams& p) {
  MagFitParams m;
  if (p.field_uT && *p.field_uT > 0.0) m.expected_field_uT = *p.field_uT;
  return m;
}

CommandResult mag_command(const SampleInput& in, Calibration c, const FitCommandParams& p) {
  if (!in.table.has_mag) invalid(in.path + ": no mag samples/columns");
  const auto h = mag_of(in);
  const MagFitParams mp = mag_fit_params(p);
  MagFitResult r;
  if (p.method == "minmax") {
    r = fit_mag_minmax(h, mp);
  } else if (p.method == "lq") {
    r = fit_mag_lq(h, mp);
  } else if (p.method == "2d") {
    r = fit_mag_2d(h, mp);
  } else if (p.method == "eye" || p.method == "diag" || p.method == "sym" || p.method == "auto") {
    r = fit_mag_ellipsoid(h, p.method, mp);
  } else {
    throw io::Failure(io::ExitCode::usage, "mag --method must be minmax, lq, eye, diag, sym, auto or 2d");
  }
  set_input(c, in);
  c.mag.calibrated = true;
  c.mag.hard_iron_uT = r.hard_iron_uT;
  c.mag.soft_iron = r.soft_iron;
  c.mag.field_uT = r.field_uT;
  c.mag.report = r.report;
  return result_of("mag", std::move(c), r.report);
}

}  // namespace bbx::calib
