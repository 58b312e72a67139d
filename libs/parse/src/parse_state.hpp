#pragma once
// Internal: what the rooms of the dump parser share while one input is parsed: the diagnostic
// sink and the per-section progress the record decoders update. Not installed.
#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <bbx/parse/diagnostic.hpp>
#include <bbx/parse/dump.hpp>
#include <bbx/parse/grammar.hpp>

namespace bbx::parse::detail {

/// Collects the diagnostics of one parse: the first max_listed_diagnostics one by one, the rest
/// counted per kind and severity (bounded memory for a dump of garbage).
class Diags {
 public:
  explicit Diags(ParseResult& r) : r_(r) {}
  void add(Severity sev, DiagKind kind, std::size_t line, std::string section, std::string field,
           std::string message) {
    if (r_.diagnostics.size() < max_listed_diagnostics) {
      r_.diagnostics.push_back(Diagnostic{sev, kind, line, std::move(section), std::move(field),
                                          std::move(message)});
      return;
    }
    ++unlisted_[static_cast<std::size_t>(kind)][sev == Severity::error ? 1 : 0];
    ++(sev == Severity::error ? r_.unlisted_errors : r_.unlisted_warnings);
  }
  /// Whether another diagnostic would be listed (callers may skip formatting a message if not).
  [[nodiscard]] bool listing() const { return r_.diagnostics.size() < max_listed_diagnostics; }
  /// Appends one not_listed diagnostic per kind and severity that went over the cap.
  void finish() {
    for (std::size_t k = 0; k < diag_kind_count; ++k) {
      for (std::size_t e = 0; e < 2; ++e) {
        const std::size_t n = unlisted_[k][e];
        if (n == 0) continue;
        r_.diagnostics.push_back(Diagnostic{
            e == 1 ? Severity::error : Severity::warning, DiagKind::not_listed, 0, "",
            std::string(to_string(static_cast<DiagKind>(k))),
            std::to_string(n) + " more " + (e == 1 ? "error" : "warning") + "(s) of kind " +
                std::string(to_string(static_cast<DiagKind>(k))) + " not listed (only the first " +
                std::to_string(max_listed_diagnostics) + " diagnostics are listed)"});
      }
    }
  }
  void add(Severity sev, DiagKind kind, std::size_t line, SectionId s, std::string field,
           std::string message) {
    add(sev, kind, line, std::string(1, section_letter(s)), std::move(field), std::move(message));
  }

 private:
  ParseResult& r_;
  std::array<std::array<std::size_t, 2>, diag_kind_count> unlisted_{};
};

/// Order bookkeeping of the open section (reset at its begin line): field order and records
/// before the header are warned about once per section.
struct SectionProgress {
  long long last_field = -1;
  std::size_t header_fields_seen = 0;
  std::size_t records_seen = 0;
  bool order_warned = false;
  bool before_header_warned = false;
  int format_version = 1;       ///< of the dump (the version line), set when the section opens
  std::size_t header_size = 0;  ///< named fields of the section's header in that format
};

/// The named-field record of a section (f, l, h, or the m/g/e header).
[[nodiscard]] inline NamedRecord& named_record(ParseResult& r, SectionId s) {
  switch (s) {
    case SectionId::f: return r.factory;
    case SectionId::l: return r.poweron;
    case SectionId::m: return r.imu.header;
    case SectionId::g: return r.gps.header;
    case SectionId::h: return r.health;
    case SectionId::e: return r.events.header;
  }
  return r.factory;
}

}  // namespace bbx::parse::detail
