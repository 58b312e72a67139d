#pragma once
// Writers of bbx-parse's output files (docs/bbx-parse.md): imu.csv, gps.csv, factory.json,
// poweron.json, health.json, events.json, parse-report.json. Deterministic: the same ParseResult gives the same bytes. The
// JSON files carry the input SHA-256 and the bbx version / git hash; the CSVs start with their
// header (imu.csv: imu_csv.hpp).
#include <filesystem>
#include <ostream>
#include <stdexcept>
#include <string>

#include <bbx/parse/dump.hpp>
#include <bbx/parse/imu_csv.hpp>  // write_imu_csv

namespace bbx::parse {

struct ReportOptions {
  bool strict = false;   ///< recorded in parse-report.json (`strict`, `strict_ok`)
};

void write_gps_csv(std::ostream& out, const ParseResult& r);
[[nodiscard]] std::string factory_json(const ParseResult& r);
[[nodiscard]] std::string poweron_json(const ParseResult& r);
/// Section h (format 2): the health counters, the same shape as factory.json.
[[nodiscard]] std::string health_json(const ParseResult& r);
/// Section e (format 2): the event-table header fields, as factory.json, plus `records`.
[[nodiscard]] std::string events_json(const ParseResult& r);
[[nodiscard]] std::string report_json(const ParseResult& r, const ReportOptions& options);

class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Creates `dir` if needed and writes the seven files. Throws WriteError naming the file.
void write_outputs(const std::filesystem::path& dir, const ParseResult& r,
                   const ReportOptions& options);

}  // namespace bbx::parse
