// bbx-parse: verify and decode a black-box serial dump into CSV/JSON (docs/bbx-parse.md).
// Thin front end: read through bbx::io, parse with libs/parse, write the output directory all or
// nothing. Exit codes: docs/exit-codes.md (and --help).
#include <bbx/parse/dump.hpp>
#include <bbx/parse/export.hpp>

#include <bbx/io/input.hpp>
#include <bbx/io/output.hpp>

#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli.hpp"

namespace {

void print_summary(const bbx::parse::ParseResult& r) {
  using bbx::parse::SectionId;
  for (const auto& d : r.diagnostics) {
    fmt::print(stderr, "{}:{}: {}: [{}{}{}] {}: {}\n", r.source_name, d.line,
               bbx::parse::to_string(d.severity), d.section.empty() ? "-" : d.section,
               d.field.empty() ? "" : "/", d.field, bbx::parse::to_string(d.kind), d.message);
  }
  fmt::print(stderr, "{}: sha256 {}  {} bytes, {} lines, format version {}\n", r.source_name,
             r.input_sha256, r.input_bytes, r.counts.total_lines, r.format_version);
  for (const SectionId s : bbx::parse::all_sections) {
    const auto& c = r.counts.of(s);
    if (!c.present) {
      fmt::print(stderr, "  section {}: absent\n", bbx::parse::section_letter(s));
      continue;
    }
    fmt::print(stderr, "  section {}: {} lines, {} accepted, {} rejected{}\n",
               bbx::parse::section_letter(s), c.lines, c.accepted, c.rejected,
               c.declared ? fmt::format(" (end line declares {})", *c.declared) : std::string());
  }
  fmt::print(stderr, "  imu: {} samples ({} expected, {} missing){}; gps: {} records\n",
             r.imu.samples.size(), r.imu.expected_samples, r.imu.missing_samples,
             r.imu.trigger_sample ? fmt::format(", trigger at index {} (t_s = 0)",
                                                r.imu.samples[*r.imu.trigger_sample].index)
                                  : std::string(", no trigger"),
             r.gps.records.size());
  fmt::print(stderr, "  other lines: {} structural, {} console, {} in unknown sections\n",
             r.counts.structural, r.counts.console, r.counts.unknown);
  fmt::print(stderr, "  {} error(s), {} warning(s)\n", r.error_count(), r.warning_count());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bbx-parse: verify and decode a black-box serial dump (docs/dump-format.md)"};
  bbx::app::setup(app, "bbx-parse",
                  "Outputs: imu.csv gps.csv factory.json poweron.json health.json events.json "
                  "parse-report.json (docs/bbx-parse.md), written all or nothing.");
  std::string input;
  std::string out_dir;
  bool strict = false;
  app.add_option("DUMP", input, "dump file, or - for standard input")->required();
  app.add_option("-o,--output", out_dir, "output directory (created if missing)")->required();
  app.add_flag("--strict", strict, "exit 7 if any diagnostic has severity error");
  return bbx::app::run(app, argc, argv, [&] {
    using bbx::io::ExitCode;
    bbx::io::Outputs outs;
    bbx::io::Input in = bbx::io::read_input(input);
    outs.protect(in);
    const std::vector<std::string> names{"imu.csv",     "gps.csv",     "factory.json",
                                         "poweron.json", "health.json", "events.json",
                                         "parse-report.json"};
    outs.claim_in_dir(out_dir, names);
    bbx::parse::ParseOptions options;
    options.source_name = input;
    options.input_sha256 = in.sha256;  // hashed once, on read
    // The parser takes the bytes over and releases them behind its scan (peak memory).
    const bbx::parse::ParseResult result =
        bbx::parse::parse_dump_owned(std::move(in.bytes), options);
    print_summary(result);
    outs.create_dir(out_dir);
    std::vector<std::unique_ptr<bbx::io::OutputFile>> files;
    for (const auto& name : names) files.push_back(outs.open(out_dir + "/" + name));
    bbx::parse::write_imu_csv(files[0]->stream(), result);
    bbx::parse::write_gps_csv(files[1]->stream(), result);
    files[2]->stream() << bbx::parse::factory_json(result);
    files[3]->stream() << bbx::parse::poweron_json(result);
    files[4]->stream() << bbx::parse::health_json(result);
    files[5]->stream() << bbx::parse::events_json(result);
    files[6]->stream() << bbx::parse::report_json(result, bbx::parse::ReportOptions{strict});
    bbx::io::commit_all(files);
    if (!result.is_dump) throw bbx::io::Failure(ExitCode::invalid, input + ": not a dump");
    if (strict && result.error_count() > 0)
      throw bbx::io::Failure(ExitCode::check_failed,
                             fmt::format("--strict: {} error(s)", result.error_count()));
    return ExitCode::ok;
  });
}
