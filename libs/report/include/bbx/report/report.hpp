#pragma once
// The forensic report of one dump (docs/bbx-report.md): parse, self-test and calibration checks,
// event analysis, navigation and orientation through the libraries, then one self-contained HTML
// document plus the machine outputs of each step. Pure library: the caller reads the inputs
// (bbx::io), writes the files and, if it wants a PDF, prints the HTML (apps/bbx-report).
//
//   bbx::report::ReportInputs in{&dump, &calib_file, nullptr};
//   bbx::report::Report r = bbx::report::make_report(in, params);  // r.files: name -> bytes
#include <string>
#include <utility>
#include <vector>

#include <bbx/event/speed_source.hpp>
#include <bbx/io/input.hpp>

namespace bbx::report {

struct ReportInputs {
  const io::Input* dump = nullptr;     ///< required: the dump under analysis
  const io::Input* calib = nullptr;    ///< optional calibration JSON (bbx-calib)
  const io::Input* factory = nullptr;  ///< optional factory-calibration dump (#[f f]#)
  const io::Input* mounting = nullptr; ///< mounting file, when ReportParams::mounting names one
};

struct ReportParams {
  /// Case fields shown first in the identification table, in the order given (key, value).
  std::vector<std::pair<std::string, std::string>> case_fields;
  /// Date of analysis, ISO 8601 (e.g. 2026-12-16 or 2026-12-16T17:00:00Z). Required: the report
  /// is deterministic, so the caller supplies "now" when the user gave no --date.
  std::string analysis_date;
  /// Mounting of the device in the vehicle, as bbx-event's --mounting (docs/vehicle.md): "" =
  /// estimated from the dump, "identity", "seed", or a file name (its text in ReportInputs::mounting).
  std::string mounting;
  /// Speed of the pre-crash tables and at time zero, as bbx-event's --speed-source: the GPS-aided
  /// inertial smoother (default; the 1 Hz GPS speed, with a limitation, when it failed) or the GPS.
  event::SpeedSource speed_source = event::SpeedSource::navigation;
  /// The exact command line, shown in the identification (words joined by spaces, as typed).
  std::string command_line;
  /// One point in `plot_decimation` samples goes into the whole-recording plots (orientation,
  /// magnetometer clouds, GPS path): 1..100. The CSV files beside the report keep every sample.
  int plot_decimation = 10;
  /// Names of the CSV/JSON files written beside report.html are fixed (docs/bbx-report.md); the
  /// HTML links them relative to itself.
  [[nodiscard]] std::vector<std::string> validate() const;
};

struct Report {
  /// Every output, report.html first, then the machine outputs of each step, as (file name,
  /// bytes); the caller writes them as one all-or-nothing set.
  std::vector<std::pair<std::string, std::string>> files;
  /// Warnings the caller prints (damage of the dump, missing calibration, ...); each one is also
  /// in the report's data-limitations section.
  std::vector<std::string> warnings;
  std::size_t events = 0;  ///< number of event sections
};

/// The output names make_report produces for these inputs, known before any analysis runs (so a
/// caller can claim them first).
[[nodiscard]] std::vector<std::string> output_names(const ReportInputs& in);

/// Throws io::Failure: usage (invalid params), invalid (not a dump, fewer than 2 samples, an
/// invalid calibration file, a factory dump without a factory record, a mounting that cannot be
/// estimated).
[[nodiscard]] Report make_report(const ReportInputs& in, const ReportParams& params);

}  // namespace bbx::report
