// bbx-report: the forensic report of a dump (docs/bbx-report.md). Thin front end: options ->
// ReportParams, inputs through bbx::io, one bbx::report::make_report call, the report and the
// machine outputs written all or nothing, then the PDF step (pdf_step.hpp) written the same way.
// Exit codes: docs/exit-codes.md (and --help).
#include <ctime>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/chrono.h>
#include <fmt/format.h>

#include <bbx/io/input.hpp>
#include <bbx/io/output.hpp>
#include <bbx/report/report.hpp>
#include <bbx/vehicle/mounting.hpp>

#include "cli.hpp"
#include "pdf_step.hpp"

namespace {

std::string now_utc_iso() { return fmt::format("{:%Y-%m-%dT%H:%M:%SZ}", fmt::gmtime(std::time(nullptr))); }

std::string command_line(int argc, char** argv) {
  std::string out;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    const bool quote = a.empty() || a.find_first_of(" \t'\"\\$") != std::string::npos;
    out += (i ? " " : "") + (quote ? "'" + a + "'" : a);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bbx-report: the forensic report of a black-box dump, HTML (+ PDF) and machine outputs (docs/bbx-report.md)"};
  bbx::app::setup(app, "bbx-report",
                  "Outputs in DIR: report.html, report.pdf (when chromium is installed) and the machine outputs "
                  "of each step (docs/bbx-report.md), written all or nothing. 4 also when the mounting cannot be "
                  "estimated from the dump. 6 also when the browser is installed but gives no PDF (report.html "
                  "is then written).");
  std::string dump_path, calib_path, factory_path, out_dir;
  std::vector<std::string> case_fields;
  bbx::report::ReportParams params;
  bbx::report_app::PdfParams pdf;
  bool no_pdf = false, quiet = false;
  app.add_option("DUMP", dump_path, "dump file, or - for standard input")->required();
  app.add_option("--calib", calib_path, "calibration file (bbx-calib)");
  app.add_option("--factory", factory_path, "factory-calibration dump (#[f f]#): self-tests, drift, poses; the "
                                            "calibration too when --calib is not given");
  app.add_option("--mounting", params.mounting, "FILE | identity | seed (default: estimated from the dump)");
  std::string speed_source = "nav";
  app.add_option("--speed-source", speed_source, "nav | gps, as bbx-event's --speed-source")
      ->check(CLI::IsMember(bbx::event::speed_source_names()))
      ->capture_default_str();
  app.add_option("--case", case_fields, "case field key=value (repeatable; shown first, in order)");
  app.add_option("--date", params.analysis_date, "date of analysis, ISO 8601 (default: now, UTC)");
  app.add_option("-o,--output", out_dir, "output directory (created if missing)")->required();
  app.add_flag("--no-pdf", no_pdf, "HTML only: skip the PDF step");
  app.add_option("--browser", pdf.browser, "headless browser for the PDF step")->capture_default_str();
  app.add_flag("-q,--quiet", quiet, "print nothing but warnings and errors");
  return bbx::app::run(app, argc, argv, [&] {
    using bbx::io::ExitCode;
    for (const auto& c : case_fields) {
      const auto eq = c.find('=');
      if (eq == std::string::npos || eq == 0) throw bbx::io::Failure(ExitCode::usage, "--case '" + c + "': use key=value");
      params.case_fields.emplace_back(c.substr(0, eq), c.substr(eq + 1));
    }
    params.speed_source = bbx::event::speed_source_from_name(speed_source).value();  // CLI::IsMember checked it
    if (params.analysis_date.empty()) params.analysis_date = now_utc_iso();
    params.command_line = command_line(argc, argv);
    if (const auto e = params.validate(); !e.empty()) throw bbx::io::Failure(ExitCode::usage, e.front());

    bbx::io::Outputs outs;
    const bbx::io::Input dump = bbx::io::read_input(dump_path);
    outs.protect(dump);
    std::optional<bbx::io::Input> calib, factory, mounting;
    if (!calib_path.empty()) outs.protect(*(calib = bbx::io::read_input(calib_path)));
    if (!factory_path.empty()) outs.protect(*(factory = bbx::io::read_input(factory_path)));
    if (bbx::vehicle::mounting_option_is_file(params.mounting))
      outs.protect(*(mounting = bbx::io::read_input(params.mounting)));
    const bbx::report::ReportInputs in{&dump, calib ? &*calib : nullptr, factory ? &*factory : nullptr,
                                       mounting ? &*mounting : nullptr};
    std::vector<std::string> names = bbx::report::output_names(in);
    names.emplace_back("report.pdf");
    outs.claim_in_dir(out_dir, names);

    const bbx::report::Report report = bbx::report::make_report(in, params);
    for (const auto& w : report.warnings) bbx::app::warning("bbx-report", w);
    outs.write_dir(out_dir, report.files);
    const std::string html = (std::filesystem::path(out_dir) / "report.html").string();
    const std::string pdf_path = (std::filesystem::path(out_dir) / "report.pdf").string();
    const auto stale_pdf = [&] {  // never removed: it is not this run's file
      if (std::filesystem::exists(pdf_path))
        bbx::app::warning("bbx-report", pdf_path + " is from an earlier run, not of this report.html");
    };
    if (!quiet) fmt::print("bbx-report: {} event(s); {} files in {}\n", report.events, report.files.size(), out_dir);
    if (no_pdf) {
      stale_pdf();
      if (!quiet) fmt::print("bbx-report: {} (PDF step skipped: --no-pdf)\n", html);
      return ExitCode::ok;
    }
    const auto printed = bbx::report_app::print_pdf(html, pdf);
    if (!printed.made) {
      stale_pdf();
      if (printed.browser_found) throw bbx::io::Failure(ExitCode::output, "report.pdf: " + printed.message);
      bbx::app::warning("bbx-report", printed.message);
      if (!quiet) fmt::print("bbx-report: {}\n", html);
      return ExitCode::ok;
    }
    outs.write(pdf_path, printed.bytes);
    if (!quiet) fmt::print("bbx-report: {}\nbbx-report: {} ({:.1f} s in the browser)\n", html, pdf_path, printed.seconds);
    return ExitCode::ok;
  });
}
