// selftest / factory subcommands and the power-on gyro bias: records of a dump -> verdicts and
// calibration (thesis 2.1.4, 3.4.2).
#include <bbx/calib/command.hpp>

#include <fmt/format.h>

#include <bbx/calib/accel_fit.hpp>
#include <bbx/calib/calibration_file.hpp>
#include <bbx/calib/dump_inputs.hpp>
#include <bbx/calib/mag_fit.hpp>
#include <bbx/calib/report_text.hpp>

#include "static_poses.hpp"

namespace bbx::calib {

namespace {

struct SelfTests {
  std::optional<ImuSelfTestResult> imu;
  std::optional<MagSelfTestResult> mag;
  std::optional<DriftResult> drift;
  [[nodiscard]] bool failed() const {
    return (imu && !imu->passed) || (mag && !mag->passed) || (drift && drift->recalibration_needed);
  }
  [[nodiscard]] std::string text() const {
    std::string out;
    if (imu) out += format_imu_self_test(*imu);
    if (mag) out += format_mag_self_test(*mag);
    if (drift) out += format_drift(*drift);
    return out;
  }
};

SelfTests self_tests(const SampleInput& in, const FactoryInputs& f, std::vector<std::string>& missing) {
  SelfTests s;
  if (f.imu_self_test) s.imu = evaluate_imu_self_test(*f.imu_self_test);
  if (f.mag_self_test) s.mag = evaluate_mag_self_test(*f.mag_self_test);
  const auto l = poweron_averages(in.dump->poweron, &missing);
  if (f.averages && l) s.drift = check_drift(*f.averages, *l);
  return s;
}

// Static averages (factory CF_GX..GZ or power-on OPC_GX..GZ) -> gyro bias at their own scale.
std::optional<Eigen::Vector3d> gyro_bias_of(const StaticAverages& a) {
  const auto lsb = imu::gyro_lsb_per_dps(a.gyro_fs_code);
  if (!lsb) return std::nullopt;
  return Eigen::Vector3d(a.gyro_raw / *lsb * imu::rad_per_deg);
}

std::string missing_text(const std::vector<std::string>& missing) {
  return missing.empty() ? std::string() : fmt::format("  missing fields: {}\n", fmt::join(missing, ", "));
}

}  // namespace

Eigen::Vector3d poweron_gyro_bias_rads(const parse::ParseResult& dump) {
  std::vector<std::string> missing;
  const auto l = poweron_averages(dump.poweron, &missing);
  if (!l)
    throw io::Failure(io::ExitCode::invalid,
                      fmt::format("power-on calibration record: missing {}", fmt::join(missing, ", ")));
  const auto bias = gyro_bias_of(*l);
  if (!bias)
    throw io::Failure(io::ExitCode::invalid,
                      fmt::format("cal_gyro_fs_code = {} is not 0..3", l->gyro_fs_code));
  return *bias;
}

CommandResult selftest_command(const SampleInput& in, bool json) {
  const FactoryInputs f = factory_inputs(in.dump->factory);
  std::vector<std::string> missing = f.missing;
  const SelfTests s = self_tests(in, f, missing);
  CommandResult out;
  if (json) {
    out.json["input_path"] = in.path;
    out.json["input_sha256"] = in.sha256;
    if (s.imu) out.json["imu"] = to_json(*s.imu);
    if (s.mag) out.json["mag"] = to_json(*s.mag);
    if (s.drift) out.json["drift"] = to_json(*s.drift);
    out.json["missing_fields"] = missing;
  }
  out.text = fmt::format("bbx-calib selftest {}\n{}{}", in.path, s.text(), missing_text(missing));
  if (!s.imu && !s.mag)
    throw io::Failure(io::ExitCode::invalid, in.path + ": the dump has no self-test record (#[f f]#)");
  out.verdict = s.failed() ? io::ExitCode::check_failed : io::ExitCode::ok;
  return out;
}

CommandResult factory_command(const SampleInput& in, Calibration c, const FitCommandParams& p) {
  const FactoryInputs f = factory_inputs(in.dump->factory);
  std::vector<std::string> missing = f.missing;
  const SelfTests s = self_tests(in, f, missing);
  if (!f.averages && !f.six_point_mps2 && !f.mag_min_max_uT && !s.imu && !s.mag)
    throw io::Failure(io::ExitCode::invalid, in.path + ": the dump has no factory calibration record "
                                                       "(#[f f]#): nothing to calibrate");
  c.provenance.input_path = in.path;
  c.provenance.input_sha256 = in.sha256;
  c.imu_self_test = s.imu;
  c.mag_self_test = s.mag;
  c.drift = s.drift;
  CommandResult out;
  if (f.averages) {
    // CF_GX..GZ: mean of CF_QTD static samples (thesis 3.4.2 item 3: usable for the gyro bias).
    if (const auto bias = gyro_bias_of(*f.averages)) {
      c.gyro.calibrated = true;
      c.gyro.bias_rads = *bias;
      c.gyro.report.method = "factory_mean";
      c.gyro.report.model = "bias";
      c.gyro.report.notes.emplace_back("mean of the factory record's static samples (CF_GX..CF_GZ)");
    }
  }
  if (f.six_point_mps2) {
    const AccelFitResult a = fit_accel_six_point(*f.six_point_mps2);
    c.accel.calibrated = true;
    c.accel.offset_mps2 = a.offset_mps2;
    c.accel.matrix = a.matrix;
    c.accel.report = a.report;
    c.accel.report.notes.emplace_back(
        "six-point from the factory record: only the vertical axis of each pose is stored, so "
        "the tilt check cannot see misaligned poses");
    out.gates_passed = out.gates_passed && a.report.passed();
    out.failed_gates = failed_gate_names(a.report);
  }
  if (f.mag_min_max_uT) {
    const MagFitResult m = fit_mag_minmax(*f.mag_min_max_uT, mag_fit_params(p));
    c.mag.calibrated = true;
    c.mag.hard_iron_uT = m.hard_iron_uT;
    c.mag.soft_iron = m.soft_iron;
    c.mag.field_uT = m.field_uT;
    c.mag.report = m.report;
    c.mag.report.notes.emplace_back(
        "min/max from the factory record: six extremes only, no coverage or residual check possible");
    out.gates_passed = out.gates_passed && m.report.passed();
    const std::string mn = failed_gate_names(m.report);
    if (!mn.empty()) out.failed_gates += (out.failed_gates.empty() ? "" : ", ") + mn;
  }
  out.text = fmt::format("bbx-calib factory {}\n{}{}{}", in.path, s.text(), format_calibration(c),
                         missing_text(missing));
  out.verdict = s.failed() ? io::ExitCode::check_failed : io::ExitCode::ok;
  out.calibration = std::move(c);
  return out;
}

}  // namespace bbx::calib
