// Decoder of `name value` record lines: sections f and l and the m/g headers
// (docs/dump-format.md section 5).
#include <algorithm>
#include <utility>

#include <fmt/format.h>

#include "decimal.hpp"
#include "section_decoders.hpp"

namespace bbx::parse::detail {

bool decode_named_field(NamedRecord& rec, SectionId s, std::string_view p, std::size_t no,
                        bool checked, SectionProgress& progress, Diags& diags) {
  const std::size_t sp = p.find(' ');
  if (sp == std::string_view::npos || sp == 0) {
    diags.add(Severity::error, DiagKind::field_count, no, s, "",
              fmt::format("expected 'name value', got '{}': rejected", p.substr(0, 40)));
    return false;
  }
  const std::string_view name = p.substr(0, sp);
  const std::string_view value = p.substr(sp + 1);
  const auto idx = field_index(rec.spec, name);
  if (!idx) {
    diags.add(Severity::warning, DiagKind::unknown_field, no, s, std::string(name.substr(0, 40)),
              fmt::format("unknown field '{}' in section {}: rejected", name.substr(0, 40),
                          section_letter(s)));
    return false;
  }
  const FieldSpec& spec = rec.spec[*idx];
  if (rec.values[*idx]) {
    diags.add(Severity::error, DiagKind::duplicate_field, no, s, std::string(name),
              fmt::format("field {} repeated (first at line {}): rejected", name,
                          rec.values[*idx]->line));
    return false;
  }
  FieldValue fv;
  fv.text = std::string(value);
  fv.checksummed = checked;
  fv.line = no;
  if (int_range(spec.type)) {
    const std::string_view tok[1] = {value};
    std::int64_t number[1] = {0};
    if (!parse_numeric_tokens(tok, std::span<const FieldSpec>(&spec, 1), number, s, no, diags)) {
      return false;
    }
    fv.number = number[0];
  } else {
    const std::string why = text_problem(spec, value);
    if (!why.empty()) {
      diags.add(Severity::error, DiagKind::bad_text, no, s, std::string(name),
                fmt::format("{}: {}: rejected", name, why));
      return false;
    }
  }
  if (spec.type == FieldType::code && fv.number != code_yes && fv.number != code_no) {
    diags.add(Severity::warning, DiagKind::invalid_code, no, s, std::string(name),
              fmt::format("field {}: {} is neither COD_SIM 21331 nor COD_NAO 20046 (kept raw)",
                          name, fv.number));
  }
  const auto i = static_cast<long long>(*idx);
  if (i < progress.last_field && !progress.order_warned) {
    progress.order_warned = true;
    diags.add(Severity::warning, DiagKind::field_order, no, s, std::string(name),
              fmt::format("field {} out of table order (accepted)", name));
  }
  progress.last_field = std::max(progress.last_field, i);
  if (progress.records_seen > 0 && !progress.before_header_warned) {
    progress.before_header_warned = true;
    diags.add(Severity::warning, DiagKind::record_before_header, no, s, std::string(name),
              fmt::format("header field {} after data records (accepted)", name));
  }
  rec.values[*idx] = std::move(fv);
  ++progress.header_fields_seen;
  return true;
}

}  // namespace bbx::parse::detail
