// gather_evidence: the same library calls, with the same parameters, as bbx-parse, bbx-calib
// factory, bbx-event, bbx-nav and bbx-fuse make on these inputs (their docs/ pages), so every number
// in the report equals the number those tools write.
#include "evidence.hpp"

#include <exception>
#include <stdexcept>

#include <fmt/format.h>

#include <bbx/calib/command.hpp>
#include <bbx/calib/imu_model.hpp>
#include <bbx/calib/sample_input.hpp>
#include <bbx/event/capture.hpp>
#include <bbx/event/nav_speed.hpp>
#include <bbx/io/exit_code.hpp>
#include <bbx/nav/dump_input.hpp>
#include <bbx/parse/damage.hpp>
#include <bbx/version.hpp>

namespace bbx::report {
namespace {

using io::ExitCode;
using io::Failure;

parse::ParseResult parse_input(const io::Input& in) {
  parse::ParseOptions options;
  options.source_name = in.name;
  options.input_sha256 = in.sha256;
  return parse::parse_dump(in.bytes, options);
}

void calibrate(Evidence& e, const ReportParams& params) {
  if (e.in.factory) {
    calib::SampleInput factory = calib::load_dump(*e.in.factory);
    e.factory_inputs = calib::factory_inputs(factory.dump->factory);
    if (!e.in.calib) {
      const calib::Calibration start =
          calib::start_calibration({std::nullopt, "factory", params.analysis_date, false});
      calib::CommandResult r = calib::factory_command(factory, start, {});
      e.factory_gates_passed = r.gates_passed;
      e.factory_failed_gates = r.failed_gates;
      if (r.calibration) e.calib = *r.calibration;
      e.calib_source = fmt::format("factory dump {} (the procedure of bbx-calib factory){}", e.in.factory->name,
                                   r.gates_passed ? "" : "; failed gates: " + r.failed_gates);
    }
    e.factory_dump = std::move(*factory.dump);
    if (!e.factory_inputs->averages) {
      e.drift_note = "the factory record has no static averages (CF_AX..CF_GZ)";
    } else if (const auto on = calib::poweron_averages(e.dump.poweron)) {
      e.drift = calib::check_drift(*e.factory_inputs->averages, *on);
    } else {
      e.drift_note = "this dump has no power-on averages (section l)";
    }
  } else {
    e.drift_note = "no factory dump given (--factory): factory-vs-power-on drift not checked";
  }
  if (e.in.calib) {
    e.calib = calib::read_calibration_input(*e.in.calib);
    e.calib_source = "calibration file " + e.in.calib->name;
  }
  if (!e.in.calib && !e.in.factory) e.calib_source = "none: datasheet scale, sensor offsets uncorrected";
  e.samples = calib::apply_calibration(e.calib, e.dump.imu.samples);
}

void navigate(Evidence& e) {
  try {
    e.nav = nav::navigate(nav::dump_nav_input(e.samples, e.dump, e.mounting.body_from_mpu).input, e.nav_params);
  } catch (const std::exception& ex) {
    e.nav_problem = std::string("navigation failed: ") + ex.what();
  }
}

void analyse_events(Evidence& e, const ReportParams& params) {
  std::vector<std::string> assumed;
  e.capture = event::capture_info(e.dump, version_string, &assumed);
  e.mounting = vehicle::mounting_for_option(params.mounting, e.samples, e.dump.gps.records,
                                            e.in.mounting ? std::string_view{e.in.mounting->bytes} : std::string_view{});
  if (!e.mounting.valid)
    throw Failure(ExitCode::invalid,
                  fmt::format("the mounting cannot be used: {} (give --mounting FILE|identity|seed)",
                              e.mounting.problems.empty() ? "no reason given" : e.mounting.problems.front()));
  if (!e.calib.accel.calibrated) e.event_params.accel_scale_sigma = event::uncalibrated_accel_scale_sigma;
  navigate(e);  // the speed source, as bbx-event's (event::navigated_speed on the same inputs)
  event::NavSpeed speed;
  if (params.speed_source == event::SpeedSource::navigation) {
    if (e.nav)
      speed = event::checked_speed(*e.nav);
    else
      speed.problem = e.nav_problem;
  }
  e.analysis = event::analyze(e.samples, e.dump.gps.records, e.capture, e.mounting, e.event_params, speed.series);
  if (auto l = event::speed_fallback_limitation(speed); !l.empty()) e.analysis.limitations.push_back(std::move(l));
  for (auto& s : assumed) e.analysis.limitations.push_back(std::move(s));
  for (const auto& w : e.damage) e.analysis.limitations.push_back(w);
  if (!e.in.calib && !e.in.factory)
    e.analysis.limitations.emplace_back("no calibration file: datasheet scale, sensor offsets uncorrected");
  else
    e.analysis.limitations.push_back(fmt::format("calibration: {}", e.calib_source));
}

FilterRun run_filter(const std::vector<imu::ImuSample>& samples, fusion::FilterKind kind, std::string name) {
  FilterRun run;
  run.name = std::move(name);
  fusion::FuseParams p;
  p.filter = kind;
  p.mode = fusion::FusionMode::marg;
  p.init = fusion::InitMode::identity;
  try {
    run.result = fusion::fuse(samples, p);
  } catch (const std::exception& ex) {
    run.problem = ex.what();
  }
  return run;
}

}  // namespace

Evidence gather_evidence(const ReportInputs& in, const ReportParams& params) {
  if (!in.dump) throw std::invalid_argument("gather_evidence: no dump");
  Evidence e;
  e.in = in;
  e.dump = parse_input(*in.dump);
  if (!e.dump.is_dump) throw Failure(ExitCode::invalid, in.dump->name + ": not a dump");
  if (e.dump.imu.samples.size() < 2) throw Failure(ExitCode::invalid, in.dump->name + ": fewer than 2 IMU samples");
  e.damage = parse::damage_warnings(e.dump);
  calibrate(e, params);
  analyse_events(e, params);
  e.default_filter = run_filter(e.samples, fusion::FilterKind::bbx, "bbx (bbx-fuse's default)");
  e.seed_filter = run_filter(e.samples, fusion::FilterKind::madgwick, "Madgwick (the seed's, beta 0.1)");
  return e;
}

}  // namespace bbx::report
