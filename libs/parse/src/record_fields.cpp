// Pieces shared by the record decoders: token splitting, numeric tokens, text values, order.
#include <algorithm>
#include <cstdint>

#include <fmt/format.h>

#include "decimal.hpp"
#include "framing.hpp"
#include "lex.hpp"
#include "section_decoders.hpp"

namespace bbx::parse::detail {

std::optional<RecordPayload> check_record_line(std::string_view t, std::size_t no, SectionId s,
                                               Diags& diags) {
  const auto reject = [&](DiagKind k, std::string msg) {
    diags.add(Severity::error, k, no, s, "", std::move(msg));
    return std::nullopt;
  };
  if (t.size() > max_record_line_bytes) {
    return reject(DiagKind::line_too_long, fmt::format("record line of {} bytes (limit {}): "
                                                       "rejected",
                                                       t.size(), max_record_line_bytes));
  }
  if (!all_printable(t)) {
    return reject(DiagKind::binary_bytes,
                  fmt::format("non-printable {} in a record line: rejected", describe_byte(t)));
  }
  const CrcSplit crc = split_checksum(t);
  if (crc.status == CrcStatus::mismatch) {
    return reject(DiagKind::bad_checksum,
                  fmt::format("checksum mismatch (line says {:04X}, computed {:04X}): rejected",
                              crc.declared, crc.computed));
  }
  if (crc.status == CrcStatus::malformed) {
    return reject(DiagKind::bad_checksum,
                  "malformed checksum suffix (expected ' *HHHH'): rejected");
  }
  return RecordPayload{crc.payload, crc.status == CrcStatus::ok};
}

bool split_tokens(std::string_view p, std::span<std::string_view> tok, SectionId s,
                  std::size_t line, Diags& diags) {
  const std::size_t n = tok.size();
  std::size_t k = 0;
  std::size_t start = 0;
  while (true) {
    std::size_t sp = p.find(' ', start);
    if (sp == std::string_view::npos) sp = p.size();
    if (k < n) tok[k] = p.substr(start, sp - start);
    ++k;
    if (sp == p.size()) break;
    start = sp + 1;
  }
  bool empty_token = false;
  for (std::size_t i = 0; i < std::min(k, n); ++i) empty_token = empty_token || tok[i].empty();
  if (k != n || empty_token) {
    diags.add(Severity::error, DiagKind::field_count, line, s, "",
              empty_token ? std::string("empty field (double or trailing space): rejected")
                          : fmt::format("{} fields, expected {}: rejected", k, n));
    return false;
  }
  return true;
}

bool parse_numeric_tokens(std::span<const std::string_view> tok, std::span<const FieldSpec> spec,
                          std::span<std::int64_t> values, SectionId s, std::size_t line,
                          Diags& diags) {
  for (std::size_t k = 0; k < values.size(); ++k) {
    const FieldSpec& f = spec[k];
    const NumStatus st = parse_typed(tok[k], f.type, values[k]);
    if (st == NumStatus::ok) continue;
    diags.add(Severity::error,
              st == NumStatus::not_a_number ? DiagKind::not_a_number : DiagKind::out_of_range,
              line, s, std::string(f.name),
              st == NumStatus::not_a_number
                  ? fmt::format("{}: '{}' is not a decimal integer: rejected", f.name, tok[k])
                  : fmt::format("{}: {} outside type {}: rejected", f.name, tok[k], type_name(f)));
    return false;
  }
  return true;
}

std::string text_problem(const FieldSpec& spec, std::string_view v) {
  if (v.empty()) return "empty value (write '-' for empty)";
  if (v.size() > spec.max_len) {
    return fmt::format("{} characters, at most {} allowed", v.size(), spec.max_len);
  }
  if (spec.type == FieldType::token && v.find_first_of(" ,") != std::string_view::npos) {
    return "space or ',' inside a token";
  }
  if (v.front() == ' ' || v.back() == ' ') return "leading or trailing space";
  if (v.find('*') != std::string_view::npos) return "'*' inside a value";
  return {};
}

bool check_text_tokens(std::span<const std::string_view> tok, std::span<const FieldSpec> spec,
                       std::size_t first, SectionId s, std::size_t line, Diags& diags) {
  for (std::size_t k = first; k < tok.size(); ++k) {
    const std::string why = text_problem(spec[k], tok[k]);
    if (!why.empty()) {
      diags.add(Severity::error, DiagKind::bad_text, line, s, std::string(spec[k].name),
                fmt::format("{}: {}: rejected", spec[k].name, why));
      return false;
    }
  }
  return true;
}

void note_record_order(SectionProgress& progress, std::size_t header_size, SectionId s,
                       std::size_t line, Diags& diags) {
  ++progress.records_seen;
  if (progress.header_fields_seen < header_size && !progress.before_header_warned) {
    progress.before_header_warned = true;
    diags.add(Severity::warning, DiagKind::record_before_header, line, s, "",
              "data record before all header fields (accepted; records are ordered by address)");
  }
}

}  // namespace bbx::parse::detail
