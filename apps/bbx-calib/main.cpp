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
#include <bbx/io/sidecar.hpp>
#include <bbx/parse/damage.hpp>

#include "cli.hpp"
#include "options.hpp"

namespace {

using namespace bbx;
using io::ExitCode;
using calib_app::Options;

std::optional<io::Input> read_if(const std::string& path, io::Outputs& outs) {
  if (path.empty()) return std::nullopt;
  return [&](io::Input in) { outs.protect(in); return in; }(io::read_input(path));
}

ExitCode run(Options& o) {
  io::Outputs outs;
  const auto in = read_if(o.input, outs), cal = read_if(o.calib_file, outs), base = read_if(o.base, outs);
  const auto acel = read_if(o.acel, outs), giro = read_if(o.giro, outs), mag = read_if(o.mag, outs);
  if (o.command == "apply" && o.output.empty()) o.output = "-";
  if (!o.output.empty()) outs.claim(o.output);
  calib::StartParams sp{std::nullopt, o.command + (o.method.empty() ? "" : " --method " + o.method), o.date, o.force};
  if (base) sp.base = calib::read_calibration_input(*base);
  const calib::Calibration start = calib::start_calibration(sp);
  const calib::MatlabScales scales{o.csv.accel_fs_code, o.csv.gyro_fs_code, o.csv.mag_output_bits};
  o.fit.method = o.method;
  // A damaged dump is used, never silently (its damage on stderr; apply also records it).
  const auto load = [&](bool dump_only) {
    auto s = dump_only ? calib::load_dump(*in) : calib::load_samples(*in, o.csv);
    if (s.dump) for (const auto& w : parse::damage_warnings(*s.dump)) app::warning("bbx-calib", w);
    return s;
  };
  calib::CommandResult r;
  if (o.command == "apply") {
    if (o.meta.empty()) o.meta = io::default_sidecar_path(o.output);
    if (!o.meta.empty()) outs.claim(o.meta);
    const calib::ApplyResult a = calib::apply_command(calib::load_samples(*in, o.csv), *cal);
    for (const auto& w : a.warnings) app::warning("bbx-calib", w);
    if (o.meta.empty()) {
      outs.write(o.output, a.csv);
    } else {  // both or neither
      const auto csv = outs.open(o.output), meta = outs.open(o.meta);
      csv->stream() << a.csv;
      meta->stream() << a.sidecar.dump(2) << '\n';
      io::commit_all({&csv, &meta});
    }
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
    r = calib::check_command(load(false), calib::read_calibration_input(*cal),
                             o.calib_file, o.check);
  } else if (o.command == "selftest") {
    r = calib::selftest_command(load(true), o.json);
  } else if (o.command == "factory") {
    r = calib::factory_command(load(true), start, o.fit);
  } else {
    const auto samples = load(false);
    r = o.command == "gyro"    ? calib::gyro_command(samples, start, o.fit)
        : o.command == "accel" ? calib::accel_command(samples, start, o.fit)
                               : calib::mag_command(samples, start, o.fit);
  }
  const std::string file = r.calibration ? calib::write_calibration(*r.calibration) : std::string();
  std::fputs(!o.json ? r.text.c_str() : r.calibration ? "" : (r.json.dump(2) + "\n").c_str(), stdout);
  if (!r.gates_passed) {
    app::error("bbx-calib", "failed gates: " + r.failed_gates);
    if (!o.force)
      throw io::Failure(ExitCode::refused, "refused: a quality gate failed; nothing written. Collect "
                                           "the data the gate asks for, or pass --force.");
  }
  if (r.calibration && o.json) std::fputs(file.c_str(), stdout);  // only a file that may be written
  if (r.calibration && !o.output.empty()) {
    outs.write(o.output, file);
    if (!o.json) fmt::print("wrote {}\n", o.output);
  }
  return r.verdict;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bbx-calib: self-tests and calibration for the bbx black box (thesis 2.1.4, 2.2, 4.1, 4.2)"};
  app::setup(app, "bbx-calib");
  app.require_subcommand(1, 1);
  calib_app::Options o;
  calib_app::declare_options(app, o);
  for (auto* sc : app.get_subcommands({})) sc->footer(app.get_footer());
  return app::run(app, argc, argv, [&] {
    o.command = app.get_subcommands().front()->get_name();
    if (o.method.empty()) o.method = o.command == "gyro" ? "mean" : o.command == "accel" ? "lsq" : o.command == "mag" ? "auto" : "";
    if (const auto why = o.check.validate(); !why.empty()) throw io::Failure(ExitCode::usage, why.front());
    return run(o);
  });
}
