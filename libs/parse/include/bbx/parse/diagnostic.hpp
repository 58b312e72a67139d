#pragma once
// A parse diagnostic: what went wrong, where (line, section, field) and how bad. Kinds and their
// severities are the table of docs/dump-format.md section 9.
#include <cstddef>
#include <string>
#include <string_view>

namespace bbx::parse {

enum class Severity { warning, error };

enum class DiagKind {
  not_a_dump,
  no_version,
  bad_version,
  duplicate_version,
  no_end_marker,
  no_final_newline,
  unclosed_section,
  stray_end,
  duplicate_section,
  unknown_section,
  count_mismatch,
  no_count,
  bad_checksum,
  no_checksum,
  binary_bytes,
  line_too_long,
  field_count,
  not_a_number,
  out_of_range,
  bad_text,
  unknown_field,
  duplicate_field,
  field_order,
  missing_field,
  invalid_code,
  record_before_header,
  inconsistent_header,
  address_mismatch,
  outside_recorded_range,
  duplicate_sample,
  missing_samples,
  cross_check,
  damaged_structure,
  record_outside_section,
  not_listed,
};
inline constexpr std::size_t diag_kind_count = static_cast<std::size_t>(DiagKind::not_listed) + 1;

/// At most this many diagnostics are listed one by one; the rest are counted per kind and
/// severity in one `not_listed` diagnostic each (docs/dump-format.md section 9).
inline constexpr std::size_t max_listed_diagnostics = 10000;

/// snake_case name of a kind, as in the doc table and parse-report.json.
[[nodiscard]] std::string_view to_string(DiagKind kind);
[[nodiscard]] std::string_view to_string(Severity severity);

struct Diagnostic {
  Severity severity = Severity::error;
  DiagKind kind = DiagKind::not_a_dump;
  std::size_t line = 0;   ///< 1-based input line; 0 = the input as a whole
  std::string section;    ///< "f", "l", "m", "g", the unknown letter, or "" outside sections
  std::string field;      ///< grammar field name, or ""
  std::string message;    ///< the cause, in words
  friend bool operator==(const Diagnostic&, const Diagnostic&) = default;
};

}  // namespace bbx::parse
