// bbx-nav: GPS-aided inertial navigation of a dump (docs/bbx-nav.md). Thin front end: options ->
// NavParams, inputs through bbx::io, parse (bbx::parse), calibrate (bbx::calib), mounting
// (bbx::vehicle), one bbx::nav::navigate call, nav.csv + sidecar JSON written all or nothing.
// Exit codes: docs/exit-codes.md (and --help).
#include <filesystem>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <bbx/calib/command.hpp>
#include <bbx/calib/imu_model.hpp>
#include <bbx/io/input.hpp>
#include <bbx/io/output.hpp>
#include <bbx/nav/dump_input.hpp>
#include <bbx/nav/nav_output.hpp>
#include <bbx/nav/navigate.hpp>
#include <bbx/parse/damage.hpp>
#include <bbx/parse/dump.hpp>
#include <bbx/vehicle/mounting.hpp>
#include <bbx/version.hpp>

#include "cli.hpp"

int main(int argc, char** argv) {
  CLI::App app{"bbx-nav: GPS-aided inertial navigation (error-state Kalman filter + RTS smoother)"};
  bbx::app::setup(app, "bbx-nav",
                  "Outputs: nav.csv and its sidecar JSON (docs/bbx-nav.md), written all or nothing. 4 also "
                  "for fewer than 2 IMU samples, an unusable mounting (give --mounting) and a failed "
                  "navigation.");
  std::string dump_path, calib_path, mounting = "estimate", out_path, meta_path;
  bbx::nav::NavParams p;
  bool no_mag = false;
  app.add_option("dump", dump_path, "black-box dump, or - for standard input")->required();
  app.add_option("--calib", calib_path, "bbx-calib calibration JSON");
  app.add_option("--mounting", mounting, "estimate | identity | seed | FILE (docs/vehicle.md)");
  app.add_option("-o,--output", out_path, "nav.csv")->required();
  app.add_option("--meta", meta_path, "sidecar JSON (default: output with .json)");
  app.add_option("--declination", p.declination_deg, "declination override, deg east (default IGRF-13)");
  app.add_option("--gravity", p.gravity_mps2, "local gravity override, m/s^2");
  app.add_option("--gps-latency", p.gps_latency_s, "override the parser's GPS fix time: fix = record stamp - this, s");
  app.add_flag("--no-mag", no_mag, "do not use the magnetometer heading");
  app.add_option("--noise-adapt-passes", p.noise_adapt_passes,
                 "forward passes that estimate the measurement noises from the innovations (0-8, default 0)");
  return bbx::app::run(app, argc, argv, [&] {
    using bbx::io::ExitCode;
    using bbx::io::Failure;
    p.use_magnetometer = !no_mag;
    if (const auto e = p.validate(); !e.empty()) throw Failure(ExitCode::usage, e.front());
    if (meta_path.empty()) meta_path = std::filesystem::path(out_path).replace_extension(".json").string();
    bbx::io::Outputs outs;
    const bbx::io::Input in = bbx::io::read_input(dump_path);
    outs.protect(in);
    std::optional<bbx::io::Input> calib_in, mounting_in;
    if (!calib_path.empty()) outs.protect(*(calib_in = bbx::io::read_input(calib_path)));
    if (bbx::vehicle::mounting_option_is_file(mounting)) outs.protect(*(mounting_in = bbx::io::read_input(mounting)));
    outs.claim(out_path);
    outs.claim(meta_path);

    bbx::parse::ParseOptions options;
    options.source_name = dump_path;
    options.input_sha256 = in.sha256;  // hashed once, on read
    const bbx::parse::ParseResult dump = bbx::parse::parse_dump(in.bytes, options);
    if (!dump.is_dump || dump.imu.samples.size() < 2)
      throw Failure(ExitCode::invalid, dump_path + ": not a dump or fewer than 2 IMU samples");
    nlohmann::json meta{{"tool", "bbx-nav"}, {"bbx_version", bbx::version_string}, {"git_hash", bbx::git_hash},
                        {"input", {{"path", dump_path}, {"sha256", in.sha256}, {"parse_errors", dump.error_count()},
                                   {"damage", bbx::parse::damage_warnings(dump)}}}};
    for (const auto& w : bbx::parse::damage_warnings(dump)) bbx::app::warning("bbx-nav", w);
    bbx::calib::Calibration calib;
    if (calib_in) {
      calib = bbx::calib::read_calibration_input(*calib_in);
      meta["calibration"] = {{"path", calib_path}, {"sha256", calib_in->sha256}};
    } else {
      bbx::app::warning("bbx-nav", "no --calib: raw datasheet-scale sensors (biases and iron not removed)");
      meta["calibration"] = nullptr;
    }
    const auto samples = bbx::calib::apply_calibration(calib, dump.imu.samples);
    const bbx::vehicle::Mounting m = bbx::vehicle::mounting_for_option(
        mounting, samples, dump.gps.records, mounting_in ? std::string_view{mounting_in->bytes} : std::string_view{});
    if (!m.valid)
      throw Failure(ExitCode::invalid, fmt::format("mounting '{}' unusable: {} (give --mounting)", mounting,
                                                   m.problems.empty() ? "no reason given" : m.problems.front()));
    meta["mounting"] = {{"method", bbx::vehicle::to_string(m.method)}, {"uncertainty_deg", m.uncertainty_deg},
                        {"body_from_mpu", {{m.body_from_mpu(0, 0), m.body_from_mpu(0, 1), m.body_from_mpu(0, 2)},
                                           {m.body_from_mpu(1, 0), m.body_from_mpu(1, 1), m.body_from_mpu(1, 2)},
                                           {m.body_from_mpu(2, 0), m.body_from_mpu(2, 1), m.body_from_mpu(2, 2)}}},
                        {"problems", m.problems}};

    const auto nav_input = bbx::nav::dump_nav_input(samples, dump, m.body_from_mpu);
    bbx::nav::NavResult r;
    try {
      r = bbx::nav::navigate(nav_input.input, p);
    } catch (const Failure&) {
      throw;
    } catch (const std::exception& e) { throw Failure(ExitCode::invalid, std::string("navigation failed: ") + e.what()); }
    meta["parameters"] = bbx::nav::params_json(p);
    meta["result"] = bbx::nav::summary_json(r, m.body_from_mpu);
    meta["result"]["gps_records_untimed"] = nav_input.gps_untimed;

    const auto csv = outs.open(out_path);
    bbx::nav::write_nav_csv(csv->stream(), r);
    const auto meta_file = outs.open(meta_path);
    meta_file->stream() << meta.dump(2) << "\n";
    bbx::io::commit_all({&csv, &meta_file});
    for (const auto& w : r.warnings) bbx::app::warning("bbx-nav", w);
    const auto& last = r.smoothed.back();
    fmt::print("bbx-nav: {} samples, mounting {} ({:.2f} deg), declination {:.2f} deg ({}), final speed {:.2f} km/h\n",
               r.smoothed.size(), bbx::vehicle::to_string(m.method), m.uncertainty_deg, r.declination_deg,
               r.declination_source, last.velocity_ned_mps.norm() * 3.6);
    return ExitCode::ok;
  });
}
