// bbx-calib: self-tests and sensor calibration of a black-box dump or a CSV capture.
// Thin front end: options -> Params -> one libs/calib procedure (bbx/calib/command.hpp) -> print
// and write through bbx::io. Exit codes: docs/exit-codes.md (and --help).
#include <cstdio>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <bbx/calib/calibration_file.hpp>
#include <bbx/calib/check.hpp>
#include <bbx/calib/command.hpp>
#include <bbx/io/input.hpp>
#include <bbx/io/output.hpp>

#include "cli.hpp"

namespace {

using namespace bbx;
using io::ExitCode;

struct Options {
  std::string command, input, output, base, calib_file, method, date, acel, giro, mag, dir;
  bool json = false, force = false;
  calib::CsvInputParams csv;
  calib::FitCommandParams fit;
  calib::CheckParams check;
};

std::optional<io::Input> read_if(const std::string& path, io::Outputs& outs) {
  if (path.empty()) return std::nullopt;
  io::Input in = io::read_input(path);
  outs.protect(in);
  return in;
}

ExitCode run(Options& o) {
  io::Outputs outs;
  const auto in = read_if(o.input, outs), cal = read_if(o.calib_file, outs), base = read_if(o.base, outs);
  const auto acel = read_if(o.acel, outs), giro = read_if(o.giro, outs), mag = read_if(o.mag, outs);
  const bool to_stdout = o.command == "apply" && (o.output.empty() || o.output == "-");
  if (to_stdout) o.output = "-";
  if (!o.output.empty()) outs.claim(o.output);
  calib::StartParams sp{std::nullopt, o.command + (o.method.empty() ? "" : " --method " + o.method), o.date, o.force};
  if (base) sp.base = calib::read_calibration_input(*base);
  const calib::Calibration start = calib::start_calibration(sp);
  const calib::MatlabScales scales{o.csv.accel_fs_code, o.csv.gyro_fs_code, o.csv.mag_output_bits};
  o.fit.method = o.method;
  calib::CommandResult r;
  if (o.command == "apply") {
    outs.write(o.output, calib::apply_command(calib::load_samples(*in, o.csv), *cal));
    return ExitCode::ok;
  } else if (o.command == "export") {
    const auto files = calib::export_files(calib::read_calibration_input(*cal), scales);
    std::vector<std::string> names;
    for (const auto& f : files) names.push_back(f.first);
    outs.claim_in_dir(o.dir, names);
    outs.write_dir(o.dir, files);
    for (const auto& f : files) fmt::print("wrote {}/{}\n", o.dir, f.first);
    return ExitCode::ok;
  } else if (o.command == "import") {
    r = calib::import_command({acel ? &*acel : nullptr, giro ? &*giro : nullptr, mag ? &*mag : nullptr},
                              start, {scales, o.fit.field_uT});
  } else if (o.command == "check") {
    r = calib::check_command(calib::load_samples(*in, o.csv), calib::read_calibration_input(*cal),
                             o.calib_file, o.check);
  } else if (o.command == "selftest") {
    r = calib::selftest_command(calib::load_dump(*in), o.json);
  } else if (o.command == "factory") {
    r = calib::factory_command(calib::load_dump(*in), start, o.fit);
  } else {
    const auto samples = calib::load_samples(*in, o.csv);
    r = o.command == "gyro"    ? calib::gyro_command(samples, start, o.fit)
        : o.command == "accel" ? calib::accel_command(samples, start, o.fit)
                               : calib::mag_command(samples, start, o.fit);
  }
  const std::string file = r.calibration ? calib::write_calibration(*r.calibration) : std::string();
  if (o.json) {
    std::fputs(r.calibration ? file.c_str() : (r.json.dump(2) + "\n").c_str(), stdout);
  } else {
    std::fputs(r.text.c_str(), stdout);
  }
  if (!r.gates_passed) {
    app::error("bbx-calib", "failed gates: " + r.failed_gates);
    if (!o.force)
      throw io::Failure(ExitCode::refused, "refused: a quality gate failed; nothing written. Collect "
                                           "the data the gate asks for, or pass --force.");
  }
  if (r.calibration && !o.output.empty()) {
    outs.write(o.output, file);
    if (!o.json) fmt::print("wrote {}\n", o.output);
  }
  return r.verdict;
}

CLI::App* input_command(CLI::App& app, Options& o, const char* name, const char* help, bool writes) {
  auto* sc = app.add_subcommand(name, help);
  sc->add_option("input", o.input, "dump file, CSV with ax_raw.. or ax_mps2.. columns, or - (stdin)")->required();
  sc->add_option("--accel-fs", o.csv.accel_fs_code, "ACCEL_FS_SEL code of raw CSV columns (0..3 = +-2..16 g)")
      ->check(CLI::Range(0, 3))->capture_default_str();
  sc->add_option("--gyro-fs", o.csv.gyro_fs_code, "GYRO_FS_SEL code of raw CSV columns (0..3 = +-250..2000 dps)")
      ->check(CLI::Range(0, 3))->capture_default_str();
  sc->add_flag("--json", o.json, "print JSON instead of the readable summary");
  if (writes) {
    sc->add_option("-o,--output", o.output, "calibration file to write (calib.json)");
    sc->add_option("--base", o.base, "start from this calibration file (other sensors kept)");
    sc->add_flag("--force", o.force, "write even if a quality gate fails (recorded in the file)");
    sc->add_option("--date", o.date, "creation time to record (ISO 8601; default: now, UTC)");
  }
  return sc;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bbx-calib: self-tests and calibration for the bbx black box (thesis 2.1.4, 2.2, 4.1, 4.2)"};
  app::setup(app, "bbx-calib");
  app.require_subcommand(1, 1);
  Options o;
  input_command(app, o, "factory", "self-tests, six-point, min/max and drift check from a dump's #[f f]# / #[l l]#", true)
      ->add_option("--field-uT", o.fit.field_uT, "expected local field (plausibility within x1.5)");
  input_command(app, o, "selftest", "IMU and AK8963 self-test verdicts (and drift) from a dump", false);
  input_command(app, o, "gyro", "gyro bias from a static capture (eq. 2.10)", true)
      ->add_option("--method", o.method, "mean | static-intervals")->default_str("mean");
  auto* accel = input_command(app, o, "accel", "accelerometer calibration from static poses", true);
  accel->add_option("--method", o.method, "six-point | lsq (auto model) | axis | misalignment")->default_str("lsq");
  accel->add_option("--gravity-mps2", o.fit.gravity_mps2, "magnitude to fit |a| to")->capture_default_str();
  auto* mag = input_command(app, o, "mag", "magnetometer hard/soft-iron calibration", true);
  mag->add_option("--method", o.method, "minmax | lq | eye | diag | sym | auto | 2d")->default_str("auto");
  mag->add_option("--field-uT", o.fit.field_uT, "expected local field (plausibility within x1.5)");
  auto* apply = input_command(app, o, "apply", "write a calibrated CSV from an input and a calibration file", false);
  apply->add_option("-c,--calib", o.calib_file, "calibration file")->required();
  apply->add_option("-o,--output", o.output, "CSV to write (default - = stdout)");
  auto* check = input_command(app, o, "check", "evaluate a calibration on new data (exit 7 if a check gate fails)", false);
  check->add_option("-c,--calib", o.calib_file, "calibration file")->required();
  check->add_option("--gravity-mps2", o.check.gravity_mps2, "magnitude |a| should have")->capture_default_str();
  check->add_option("--accel-max-mg", o.check.accel_residual_max_mg, "gate: rms |a|-g after correction [mg]")->capture_default_str();
  check->add_option("--gyro-max-dps", o.check.gyro_static_rate_max_dps, "gate: static corrected rate [dps]")->capture_default_str();
  check->add_option("--mag-max-percent", o.check.mag_residual_max_percent, "gate: radial residual [%]")->capture_default_str();
  auto* imp = app.add_subcommand("import", "read the thesis's MATLAB calib_acel/giro/mag.txt into a calibration file");
  imp->add_option("--acel", o.acel, "calib_acel.txt");
  imp->add_option("--giro", o.giro, "calib_giro.txt");
  imp->add_option("--mag", o.mag, "calib_mag.txt");
  imp->add_option("--accel-fs", o.csv.accel_fs_code, "ACCEL_FS_SEL of the MATLAB capture")->check(CLI::Range(0, 3))->capture_default_str();
  imp->add_option("--gyro-fs", o.csv.gyro_fs_code, "GYRO_FS_SEL of the MATLAB capture")->check(CLI::Range(0, 3))->capture_default_str();
  imp->add_option("--field-uT", o.fit.field_uT, "field strength to record (not in calib_mag.txt)");
  imp->add_option("-o,--output", o.output, "calibration file to write");
  imp->add_option("--date", o.date, "creation time to record");
  imp->add_flag("--json", o.json, "print the JSON");
  auto* exp = app.add_subcommand("export", "write calib_acel/giro/mag.txt (thesis MATLAB format)");
  exp->add_option("-c,--calib", o.calib_file, "calibration file")->required();
  exp->add_option("--dir", o.dir, "directory to write into")->default_val(".");
  exp->add_option("--accel-fs", o.csv.accel_fs_code, "ACCEL_FS_SEL to express counts in")->check(CLI::Range(0, 3))->capture_default_str();
  exp->add_option("--gyro-fs", o.csv.gyro_fs_code, "GYRO_FS_SEL to express counts in")->check(CLI::Range(0, 3))->capture_default_str();
  for (auto* sc : app.get_subcommands({})) sc->footer(app.get_footer());
  return app::run(app, argc, argv, [&] {
    o.command = app.get_subcommands().front()->get_name();
    if (o.method.empty()) o.method = o.command == "gyro" ? "mean" : o.command == "accel" ? "lsq" : o.command == "mag" ? "auto" : "";
    if (const auto why = o.check.validate(); !why.empty()) throw io::Failure(ExitCode::usage, why.front());
    return run(o);
  });
}
