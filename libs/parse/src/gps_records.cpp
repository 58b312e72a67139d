// Decoder of g message records (gps_record_fields, docs/dump-format.md section 7): numeric fields
// first, then the raw NMEA text fields, kept as printed ("-" = empty).
#include <array>
#include <cstdint>

#include <fmt/format.h>

#include "section_decoders.hpp"

namespace bbx::parse::detail {

bool decode_gps_record(std::string_view p, std::size_t no, bool checked,
                       SectionProgress& progress, std::vector<GpsRecord>& out, Diags& diags) {
  std::array<std::string_view, gps_record_fields.size()> tok;
  if (!split_tokens(p, tok, SectionId::g, no, diags)) return false;
  std::array<std::int64_t, gps_first_text_field> v{};
  if (!parse_numeric_tokens(tok, gps_record_fields, v, SectionId::g, no, diags)) return false;
  for (std::size_t k = gps_first_text_field; k < tok.size(); ++k) {
    const std::string why = text_problem(gps_record_fields[k], tok[k]);
    if (!why.empty()) {
      diags.add(Severity::error, DiagKind::bad_text, no, SectionId::g,
                std::string(gps_record_fields[k].name),
                fmt::format("{}: {}: rejected", gps_record_fields[k].name, why));
      return false;
    }
  }
  note_record_order(progress, gps_header_fields.size(), SectionId::g, no, diags);
  GpsRecord& r = out.emplace_back();
  r.index = static_cast<std::uint32_t>(v[0]);
  r.sram_address = static_cast<std::uint32_t>(v[1]);
  if (v[2] >= 0) r.mpu_address = static_cast<std::uint32_t>(v[2]);
  for (std::size_t k = 0; k < gps_text_field_count; ++k) {
    const std::string_view t = tok[k + gps_first_text_field];
    r.text[k] = t == "-" ? std::string() : std::string(t);
  }
  r.line = no;
  r.flags = checked ? 0u : static_cast<std::uint32_t>(imu::flag_no_checksum);
  return true;
}

}  // namespace bbx::parse::detail
