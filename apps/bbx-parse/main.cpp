// bbx-parse: verify and decode a black-box serial dump into CSV/JSON (docs/bbx-parse.md).
// Exit codes: 0 parsed, 1 unreadable input, 2 usage, 3 not a dump, 4 strict failure, 5 cannot
// write outputs.
#include <bbx/parse/dump.hpp>
#include <bbx/parse/export.hpp>
#include <bbx/version.hpp>

#include <cstdio>
#include <iostream>
#include <iterator>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

namespace {

enum ExitCode : int {
  exit_ok = 0,
  exit_unreadable = 1,
  exit_usage = 2,
  exit_not_a_dump = 3,
  exit_strict = 4,
  exit_write = 5,
};

std::string read_stdin() {
  std::ios::sync_with_stdio(false);
  std::cin >> std::noskipws;
  std::string bytes((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>());
  if (std::cin.bad()) throw bbx::parse::ReadError("-: read error on standard input");
  return bytes;
}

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
  app.set_version_flag("--version", fmt::format("bbx-parse {} (git {})", bbx::version_string,
                                                bbx::git_hash));
  std::string input;
  std::string out_dir;
  bool strict = false;
  app.add_option("DUMP", input, "dump file, or - for standard input")->required();
  app.add_option("-o,--output", out_dir, "output directory (created if missing)")->required();
  app.add_flag("--strict", strict, "exit 4 if any diagnostic has severity error");
  app.footer(
      "Exit codes: 0 parsed, 1 unreadable input, 2 usage error, 3 not a dump, 4 strict failure, "
      "5 cannot write outputs.\nOutputs: imu.csv gps.csv factory.json poweron.json "
      "parse-report.json (docs/bbx-parse.md).");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return exit_usage;
  }

  bbx::parse::ParseResult result;
  try {
    if (input == "-") {
      bbx::parse::ParseOptions options;
      options.source_name = "-";
      result = bbx::parse::parse_dump(read_stdin(), options);
    } else {
      result = bbx::parse::parse_dump_file(input);
    }
  } catch (const bbx::parse::ReadError& e) {
    fmt::print(stderr, "bbx-parse: {}\n", e.what());
    return exit_unreadable;
  }

  try {
    bbx::parse::write_outputs(out_dir, result, bbx::parse::ReportOptions{strict});
  } catch (const bbx::parse::WriteError& e) {
    print_summary(result);
    fmt::print(stderr, "bbx-parse: {}\n", e.what());
    return exit_write;
  }
  print_summary(result);
  if (!result.is_dump) {
    fmt::print(stderr, "bbx-parse: {}: not a dump\n", result.source_name);
    return exit_not_a_dump;
  }
  if (strict && result.error_count() > 0) {
    fmt::print(stderr, "bbx-parse: --strict: {} error(s)\n", result.error_count());
    return exit_strict;
  }
  return exit_ok;
}
