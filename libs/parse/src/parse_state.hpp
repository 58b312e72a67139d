#pragma once
// Internal: what the rooms of the dump parser share while one input is parsed: the diagnostic
// sink and the per-section progress the record decoders update. Not installed.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <bbx/parse/diagnostic.hpp>
#include <bbx/parse/dump.hpp>
#include <bbx/parse/grammar.hpp>

namespace bbx::parse::detail {

/// Collects the diagnostics of one parse.
class Diags {
 public:
  explicit Diags(std::vector<Diagnostic>& out) : out_(out) {}
  void add(Severity sev, DiagKind kind, std::size_t line, std::string section, std::string field,
           std::string message) {
    out_.push_back(Diagnostic{sev, kind, line, std::move(section), std::move(field),
                              std::move(message)});
  }
  void add(Severity sev, DiagKind kind, std::size_t line, SectionId s, std::string field,
           std::string message) {
    add(sev, kind, line, std::string(1, section_letter(s)), std::move(field), std::move(message));
  }

 private:
  std::vector<Diagnostic>& out_;
};

/// Order bookkeeping of the open section (reset at its begin line): field order and records
/// before the header are warned about once per section.
struct SectionProgress {
  long long last_field = -1;
  std::size_t header_fields_seen = 0;
  std::size_t records_seen = 0;
  bool order_warned = false;
  bool before_header_warned = false;
};

/// The named-field record of a section (f, l, or the m/g header).
[[nodiscard]] inline NamedRecord& named_record(ParseResult& r, SectionId s) {
  switch (s) {
    case SectionId::f: return r.factory;
    case SectionId::l: return r.poweron;
    case SectionId::m: return r.imu.header;
    case SectionId::g: return r.gps.header;
  }
  return r.factory;
}

}  // namespace bbx::parse::detail
