// Section 1: identification of the case, the evidence files, the device and the analysis.
#include <fmt/format.h>

#include <bbx/version.hpp>

#include "html.hpp"
#include "sections.hpp"

namespace bbx::report {
namespace {

std::string file_row(const io::Input& in) {
  return fmt::format("{} &mdash; {} bytes &mdash; SHA-256 <code class=\"hash\">{}</code>", esc(in.name),
                     in.bytes.size(), esc(in.sha256));
}

}  // namespace

std::string section_identification(const Evidence& e, const ReportParams& params) {
  std::vector<KeyValue> rows;
  for (const auto& [k, v] : params.case_fields) rows.push_back({k, "case." + k, esc(v)});
  rows.push_back({"dump analysed", "input", file_row(*e.in.dump)});
  if (e.in.calib) rows.push_back({"calibration file", "calib", file_row(*e.in.calib)});
  if (e.in.factory) rows.push_back({"factory-calibration dump", "factory", file_row(*e.in.factory)});
  const auto& l = e.dump.poweron;
  const auto serial = l.integer("device_serial");
  rows.push_back({"device serial", "device_serial",
                  !serial ? "<span class=\"flag\">not recorded (dump format 1)</span>"
                  : *serial < 0 ? "<span class=\"flag\">not programmed (-1)</span>"
                               : std::to_string(*serial)});
  const auto fw = l.text("firmware_version");
  rows.push_back({"firmware", "firmware_version",
                  fw ? esc(*fw) : "<span class=\"flag\">not recorded (dump format 1)</span>"});
  rows.push_back({"dump format", "format_version", std::to_string(e.dump.format_version)});
  rows.push_back({"analysis software", "bbx_version",
                  fmt::format("bbx {} (git {})", esc(version_string), esc(git_hash))});
  rows.push_back({"date of analysis", "analysis_date", esc(params.analysis_date)});
  rows.push_back({"command line", "command_line", "<code>" + esc(params.command_line) + "</code>"});
  return "<section id=\"identification\"><h2>1. Identification</h2>\n" +
         key_value_table("identification-table", "", rows) + "</section>\n";
}

}  // namespace bbx::report
