#pragma once
// Everything the report shows, computed once by the libraries (no number in the report is
// computed twice): the parsed dump, the calibration and its checks, the event analysis, the
// navigation and the two orientation filters. Built by gather_evidence (evidence.cpp).
#include <optional>
#include <string>
#include <vector>

#include <bbx/calib/calibration.hpp>
#include <bbx/calib/dump_inputs.hpp>
#include <bbx/event/analysis.hpp>
#include <bbx/fusion/fuse.hpp>
#include <bbx/io/input.hpp>
#include <bbx/nav/navigate.hpp>
#include <bbx/parse/dump.hpp>
#include <bbx/report/report.hpp>
#include <bbx/vehicle/mounting.hpp>

namespace bbx::report {

/// One orientation run (libs/fusion) or why it failed.
struct FilterRun {
  std::string name;     ///< e.g. "bbx (default)", "Madgwick (seed, beta 0.1)"
  std::optional<fusion::FusionResult> result;
  std::string problem;  ///< "" when result is set
};

struct Evidence {
  ReportInputs in;
  parse::ParseResult dump;
  std::optional<parse::ParseResult> factory_dump;
  std::optional<calib::FactoryInputs> factory_inputs;  ///< of the factory dump's #[f f]#

  calib::Calibration calib;          ///< applied to the samples (identity when none)
  std::string calib_source;          ///< in words: file, factory dump, or none
  bool factory_gates_passed = true;  ///< bbx-calib factory's gates, when the factory dump calibrated
  std::string factory_failed_gates;
  /// Factory averages (factory dump) against this dump's power-on averages (thesis 3.2.1).
  std::optional<calib::DriftResult> drift;
  std::string drift_note;            ///< why drift is absent, when it is

  std::vector<imu::ImuSample> samples;  ///< calibrated, MPU frame
  event::CaptureInfo capture;
  event::EventParams event_params;
  vehicle::Mounting mounting;
  event::Analysis analysis;          ///< exactly what bbx-event writes for these inputs

  nav::NavParams nav_params;
  std::optional<nav::NavResult> nav;  ///< exactly what bbx-nav writes for these inputs
  std::string nav_problem;

  FilterRun default_filter, seed_filter;
  std::vector<std::string> damage;    ///< bbx::parse::damage_warnings of the dump
};

/// Runs every step. Throws io::Failure (invalid) for inputs no report can be made of.
[[nodiscard]] Evidence gather_evidence(const ReportInputs& in, const ReportParams& params);

}  // namespace bbx::report
