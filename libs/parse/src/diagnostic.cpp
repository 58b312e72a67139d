#include <bbx/parse/diagnostic.hpp>

namespace bbx::parse {

std::string_view to_string(Severity severity) {
  return severity == Severity::error ? "error" : "warning";
}

std::string_view to_string(DiagKind kind) {
  switch (kind) {
    case DiagKind::not_a_dump: return "not_a_dump";
    case DiagKind::no_version: return "no_version";
    case DiagKind::bad_version: return "bad_version";
    case DiagKind::duplicate_version: return "duplicate_version";
    case DiagKind::no_end_marker: return "no_end_marker";
    case DiagKind::no_final_newline: return "no_final_newline";
    case DiagKind::unclosed_section: return "unclosed_section";
    case DiagKind::stray_end: return "stray_end";
    case DiagKind::duplicate_section: return "duplicate_section";
    case DiagKind::unknown_section: return "unknown_section";
    case DiagKind::count_mismatch: return "count_mismatch";
    case DiagKind::no_count: return "no_count";
    case DiagKind::bad_checksum: return "bad_checksum";
    case DiagKind::no_checksum: return "no_checksum";
    case DiagKind::binary_bytes: return "binary_bytes";
    case DiagKind::line_too_long: return "line_too_long";
    case DiagKind::field_count: return "field_count";
    case DiagKind::not_a_number: return "not_a_number";
    case DiagKind::out_of_range: return "out_of_range";
    case DiagKind::bad_text: return "bad_text";
    case DiagKind::unknown_field: return "unknown_field";
    case DiagKind::duplicate_field: return "duplicate_field";
    case DiagKind::field_order: return "field_order";
    case DiagKind::missing_field: return "missing_field";
    case DiagKind::invalid_code: return "invalid_code";
    case DiagKind::record_before_header: return "record_before_header";
    case DiagKind::inconsistent_header: return "inconsistent_header";
    case DiagKind::address_mismatch: return "address_mismatch";
    case DiagKind::outside_recorded_range: return "outside_recorded_range";
    case DiagKind::duplicate_sample: return "duplicate_sample";
    case DiagKind::missing_samples: return "missing_samples";
    case DiagKind::cross_check: return "cross_check";
    case DiagKind::damaged_structure: return "damaged_structure";
    case DiagKind::record_outside_section: return "record_outside_section";
    case DiagKind::not_listed: return "not_listed";
  }
  return "unknown";
}

}  // namespace bbx::parse
