#pragma once
// Paths and small helpers shared by the parse tests.
#include <filesystem>
#include <string>

#include <bbx/parse/dump.hpp>

namespace bbx::parse::test {

inline std::filesystem::path source_dir() { return BBX_SOURCE_DIR; }
inline std::filesystem::path testdata(const std::string& name) {
  return source_dir() / "testdata" / name;
}
inline std::string read(const std::filesystem::path& p) { return read_file_bytes(p); }

/// Diagnostic with this kind at this line (line 0 = any line)?
inline bool has_diag(const ParseResult& r, DiagKind kind, std::size_t line = 0) {
  for (const Diagnostic& d : r.diagnostics) {
    if (d.kind == kind && (line == 0 || d.line == line)) return true;
  }
  return false;
}

/// The line accounting of docs/dump-format.md section 8 holds.
inline bool counts_reconcile(const ParseResult& r) {
  std::size_t sum = r.counts.structural + r.counts.console + r.counts.unknown;
  for (const SectionId s : all_sections) {
    const SectionCount& c = r.counts.of(s);
    if (c.lines != c.accepted + c.rejected) return false;
    sum += c.lines + c.blank;
  }
  return sum == r.counts.total_lines;
}

/// Every accepted m/g line is a header value or an output record.
inline bool records_accounted(const ParseResult& r) {
  const auto present = [](const NamedRecord& n) {
    std::size_t k = 0;
    for (const auto& v : n.values) k += v ? 1u : 0u;
    return k;
  };
  return r.counts.m.accepted == r.imu.samples.size() + present(r.imu.header) &&
         r.counts.g.accepted == r.gps.records.size() + present(r.gps.header) &&
         r.counts.f.accepted == present(r.factory) && r.counts.l.accepted == present(r.poweron);
}

}  // namespace bbx::parse::test
