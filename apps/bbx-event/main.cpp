// bbx-event: Part 563 crash events of a dump in the vehicle frame (docs/bbx-event.md).
// Thin front end: inputs through bbx::io, parse (bbx::parse), calibrate (bbx::calib), mounting
// (bbx::vehicle), the speed (bbx::event::navigated_speed, libs/nav), one bbx::event::analyze call,
// the output directory written all or nothing.
// Exit codes: docs/exit-codes.md (and --help).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <bbx/calib/command.hpp>
#include <bbx/calib/imu_model.hpp>
#include <bbx/event/capture.hpp>
#include <bbx/event/nav_speed.hpp>
#include <bbx/event/report.hpp>
#include <bbx/event/speed_source.hpp>
#include <bbx/io/input.hpp>
#include <bbx/io/output.hpp>
#include <bbx/parse/damage.hpp>
#include <bbx/parse/dump.hpp>
#include <bbx/vehicle/mounting.hpp>
#include <bbx/version.hpp>

#include "cli.hpp"

int main(int argc, char** argv) {
  CLI::App app{"bbx-event: Part 563 crash events of a black-box dump in the vehicle frame (docs/bbx-event.md)"};
  bbx::app::setup(app, "bbx-event",
                  "Outputs: event.json delta_v.csv precrash.csv acceleration_563.csv rollover.csv "
                  "(docs/bbx-event.md), written all or nothing. 4 also when the mounting cannot be "
                  "estimated from the dump (give --mounting).");
  std::string input_path, calib_path, mounting_opt, out_dir, speed_source = "nav";
  bool quiet = false;
  app.add_option("DUMP", input_path, "dump file, or - for standard input")->required();
  app.add_option("--calib", calib_path, "calibration file (bbx-calib); without it the raw datasheet scale is used");
  app.add_option("--mounting", mounting_opt, "FILE | identity | seed (default: estimated from the dump)");
  app.add_option("--speed-source", speed_source,
                 "nav: GPS-aided inertial speed at every sample (bbx-nav's smoother); gps: the 1 Hz GPS speed, "
                 "interpolated. nav falls back to gps, and says so in the limitations, when the navigation fails")
      ->check(CLI::IsMember(bbx::event::speed_source_names()))
      ->capture_default_str();
  app.add_option("-o,--output", out_dir, "output directory (created if missing)")->required();
  app.add_flag("-q,--quiet", quiet, "no summary on stdout");
  return bbx::app::run(app, argc, argv, [&] {
    using bbx::io::ExitCode;
    bbx::io::Outputs outs;
    const bbx::io::Input in = bbx::io::read_input(input_path);
    outs.protect(in);
    std::optional<bbx::io::Input> calib_in, mounting_in;
    if (!calib_path.empty()) outs.protect(*(calib_in = bbx::io::read_input(calib_path)));
    if (bbx::vehicle::mounting_option_is_file(mounting_opt))
      outs.protect(*(mounting_in = bbx::io::read_input(mounting_opt)));
    const std::vector<std::string> names{"event.json", "delta_v.csv", "precrash.csv", "acceleration_563.csv",
                                         "rollover.csv"};
    outs.claim_in_dir(out_dir, names);

    bbx::parse::ParseOptions options;
    options.source_name = input_path;
    options.input_sha256 = in.sha256;  // hashed once, on read
    const bbx::parse::ParseResult dump = bbx::parse::parse_dump(in.bytes, options);
    if (!dump.is_dump) throw bbx::io::Failure(ExitCode::invalid, input_path + ": not a dump");
    if (dump.imu.samples.size() < 2) throw bbx::io::Failure(ExitCode::invalid, input_path + ": fewer than 2 IMU samples");
    const bbx::calib::Calibration calib = calib_in ? bbx::calib::read_calibration_input(*calib_in) : bbx::calib::Calibration{};
    const auto samples = bbx::calib::apply_calibration(calib, dump.imu.samples);
    std::vector<std::string> assumed;
    const auto info = bbx::event::capture_info(dump, bbx::version_string, &assumed);
    const bbx::vehicle::Mounting mounting = bbx::vehicle::mounting_for_option(
        mounting_opt, samples, dump.gps.records, mounting_in ? std::string_view{mounting_in->bytes} : std::string_view{});
    if (!mounting.valid) {
      for (const auto& p : mounting.problems) bbx::app::error("bbx-event", "mounting: " + p);
      throw bbx::io::Failure(ExitCode::invalid, "the mounting cannot be used; give --mounting FILE|identity|seed");
    }
    bbx::event::EventParams params;
    if (!calib.accel.calibrated) params.accel_scale_sigma = bbx::event::uncalibrated_accel_scale_sigma;
    bbx::event::NavSpeed speed;
    if (bbx::event::speed_source_from_name(speed_source) == bbx::event::SpeedSource::navigation)
      speed = bbx::event::navigated_speed(samples, dump, mounting);
    bbx::event::Analysis a = bbx::event::analyze(samples, dump.gps.records, info, mounting, params, speed.series);
    if (auto l = bbx::event::speed_fallback_limitation(speed); !l.empty()) {
      bbx::app::warning("bbx-event", l);
      a.limitations.push_back(std::move(l));
    }
    for (auto& s : assumed) a.limitations.push_back(s);
    for (auto& w : bbx::parse::damage_warnings(dump)) {  // nothing lost silently (issue 9)
      bbx::app::warning("bbx-event", w);
      a.limitations.push_back(std::move(w));
    }
    if (calib_path.empty()) a.limitations.emplace_back("no calibration file: datasheet scale, sensor offsets uncorrected");
    else a.limitations.push_back(fmt::format("calibration: {}", calib_path));

    outs.write_dir(out_dir, {{"event.json", bbx::event::event_json(a)},
                             {"delta_v.csv", bbx::event::delta_v_csv(a)},
                             {"precrash.csv", bbx::event::precrash_csv(a)},
                             {"acceleration_563.csv", bbx::event::acceleration_csv(a)},
                             {"rollover.csv", bbx::event::rollover_csv(a)}});
    if (!quiet) fmt::print("{}", bbx::event::summary(a));
    return ExitCode::ok;
  });
}
