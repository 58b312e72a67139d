// make_report: evidence -> sections in the order of docs/bbx-report.md -> one HTML page, plus the
// machine outputs of each step.
#include <bbx/report/report.hpp>

#include <fmt/format.h>

#include <bbx/io/exit_code.hpp>

#include "evidence.hpp"
#include "html.hpp"
#include "machine_outputs.hpp"
#include "page.hpp"
#include "sections.hpp"

namespace bbx::report {

std::vector<std::string> ReportParams::validate() const {
  std::vector<std::string> errors;
  if (analysis_date.empty()) errors.emplace_back("analysis_date is empty (give the date of analysis, ISO 8601)");
  for (const char c : analysis_date)
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == ':' || c == 'T' || c == 'Z' || c == '.' || c == '+')) {
      errors.push_back("analysis_date '" + analysis_date + "' is not ISO 8601 (e.g. 2026-12-16 or 2026-12-16T17:00:00Z)");
      break;
    }
  if (plot_decimation < 1 || plot_decimation > 100)
    errors.push_back(fmt::format("plot_decimation {} is outside 1..100", plot_decimation));
  for (const auto& [k, v] : case_fields)
    if (k.empty()) errors.emplace_back("a case field has an empty key (use key=value)");
  return errors;
}

std::vector<std::string> output_names(const ReportInputs& in) {
  std::vector<std::string> names{"report.html"};
  for (auto& n : machine_output_names(in)) names.push_back(std::move(n));
  return names;
}

Report make_report(const ReportInputs& in, const ReportParams& params) {
  if (const auto errors = params.validate(); !errors.empty()) throw io::Failure(io::ExitCode::usage, errors.front());
  const Evidence e = gather_evidence(in, params);
  Figures figures;
  std::string body = section_identification(e, params) + section_limitations(e) + section_status(e);
  for (const auto& ev : e.analysis.events) body += section_event(e, ev, figures);
  if (e.analysis.events.empty())
    body += "<section id=\"events\"><h2>4. Events</h2><p>No Part 563 event in this recording (|delta-V| of 8 km/h "
            "within 150 ms never reached).</p></section>\n";
  for (const auto& ev : e.analysis.events) body += section_precrash(e, ev, figures);
  body += section_track(e, params, figures) + section_orientation(e, params, figures) +
          section_calibration(e, params, figures) + section_appendix(output_names(in));

  std::string case_line;
  for (const auto& [k, v] : params.case_fields) case_line += esc(k) + ": " + esc(v) + " &mdash; ";
  PageParts parts{"bbx forensic report: " + in.dump->name,
                  fmt::format("<p>{}dump SHA-256 <code class=\"hash\">{}</code> &mdash; analysed {} &mdash; {} event(s)</p>",
                              case_line, esc(in.dump->sha256), esc(params.analysis_date), e.analysis.events.size()),
                  body};
  Report r;
  r.files.emplace_back("report.html", render_page(parts, figures));
  for (auto& f : machine_outputs(e)) r.files.push_back(std::move(f));
  r.warnings = e.damage;
  if (!in.calib && !in.factory) r.warnings.emplace_back("no --calib or --factory: datasheet scale, sensor offsets uncorrected");
  if (!e.nav) r.warnings.push_back(e.nav_problem);
  r.events = e.analysis.events.size();
  return r;
}

}  // namespace bbx::report
