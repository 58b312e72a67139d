#pragma once
// The sections of the report, in the order of issue 15 / docs/bbx-report.md; each returns its
// HTML (a <section>) and adds its plots to `figures`.
#include <string>
#include <vector>

#include "evidence.hpp"
#include "plot.hpp"

namespace bbx::report {

/// 1. case fields, inputs with size and SHA-256, device, tool, date, command line.
[[nodiscard]] std::string section_identification(const Evidence& e, const ReportParams& params);
/// 2. the limitations that apply to this dump, in words.
[[nodiscard]] std::string section_limitations(const Evidence& e);
/// 3. self-tests, calibration source and gates, drift, health counters, parse accounting.
[[nodiscard]] std::string section_status(const Evidence& e);
/// 4. one per event: summary, delta-V table, pulse and delta-V graphs.
[[nodiscard]] std::string section_event(const Evidence& e, const event::EventResult& ev, Figures& figures);
/// 5. one per event: the pre-crash table (-5..0 s, 2 Hz) and graphs over -20..+5 s.
[[nodiscard]] std::string section_precrash(const Evidence& e, const event::EventResult& ev, Figures& figures);
/// 6. the GPS path with time zero marked.
[[nodiscard]] std::string section_track(const Evidence& e, const ReportParams& params, Figures& figures);
/// 7. roll, pitch, heading over the whole recording: the default filter and the seed's Madgwick.
[[nodiscard]] std::string section_orientation(const Evidence& e, const ReportParams& params, Figures& figures);
/// 8. magnetometer points before/after calibration (projections), accelerometer poses.
[[nodiscard]] std::string section_calibration(const Evidence& e, const ReportParams& params, Figures& figures);
/// 9. the files beside the report, linked.
[[nodiscard]] std::string section_appendix(const std::vector<std::string>& files);

/// Sample clock -> the nearest smoothed navigation sample (nullptr outside the recording).
[[nodiscard]] const nav::NavSample* nav_sample_at(const Evidence& e, double t_s);

}  // namespace bbx::report
