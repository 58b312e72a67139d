// Decoder of g message records (gps_record_fields, docs/dump-format.md section 7): numeric fields
// first, then the raw NMEA text fields, kept as printed ("-" = empty); format 2 appends the
// sample stamps of the epoch's sentences (gps_record_fields_v2, docs/dump-format.md 13).
#include <array>
#include <optional>
#include <cstdint>

#include <fmt/format.h>

#include "section_decoders.hpp"

namespace bbx::parse::detail {
namespace {

std::optional<std::int64_t> none_if_negative(std::int64_t v) {
  return v < 0 ? std::nullopt : std::optional<std::int64_t>(v);
}

// The 7 stamp tokens after altitude_unit; the `sentences` mask and the stamps present must agree
// (a stamp without its bit, or the reverse, is damage).
bool decode_stamps(std::span<const std::string_view> tok, std::size_t no, GpsStamps& out,
                   Diags& diags) {
  std::array<std::int64_t, gps_record_fields_v2.size()> v{};
  if (!parse_numeric_tokens(tok, gps_record_fields_v2, v, SectionId::g, no, diags)) return false;
  out.sentences = static_cast<unsigned>(v[0]);
  out.rmc_sample = none_if_negative(v[1]);
  out.vtg_sample = none_if_negative(v[2]);
  out.gga_sample = none_if_negative(v[3]);
  out.gsa_sample = none_if_negative(v[4]);
  out.pps_sample = none_if_negative(v[5]);
  out.pps_offset_us = none_if_negative(v[6]);
  const auto bit = [&](unsigned b) { return (out.sentences & b) != 0; };
  const bool agree = out.rmc_sample.has_value() == bit(gps_sentence_rmc) &&
                     out.vtg_sample.has_value() == bit(gps_sentence_vtg) &&
                     out.gga_sample.has_value() == bit(gps_sentence_gga) &&
                     out.gsa_sample.has_value() == bit(gps_sentence_gsa) &&
                     out.pps_sample.has_value() == bit(gps_sentence_pps) &&
                     out.pps_offset_us.has_value() == out.pps_sample.has_value();
  if (!agree) {
    diags.add(Severity::error, DiagKind::out_of_range, no, SectionId::g, "sentences",
              fmt::format("sentences mask {} disagrees with the sample stamps present: rejected",
                          out.sentences));
  }
  return agree;
}

}  // namespace

bool decode_gps_record(std::string_view p, std::size_t no, bool checked,
                       SectionProgress& progress, std::vector<GpsRecord>& out, Diags& diags) {
  const bool v2 = progress.format_version >= 2;
  std::array<std::string_view, gps_record_fields_format2.size()> all;
  const std::span<std::string_view> tok(all.data(), gps_record_fields.size());
  if (!split_tokens(p, v2 ? std::span<std::string_view>(all) : tok, SectionId::g, no, diags)) {
    return false;
  }
  std::array<std::int64_t, gps_first_text_field> v{};
  if (!parse_numeric_tokens(tok, gps_record_fields, v, SectionId::g, no, diags)) return false;
  if (!check_text_tokens(tok, gps_record_fields, gps_first_text_field, SectionId::g, no, diags)) {
    return false;
  }
  GpsStamps stamps;
  if (v2 && !decode_stamps(std::span<const std::string_view>(all).subspan(tok.size()), no, stamps,
                           diags)) {
    return false;
  }
  note_record_order(progress, progress.header_size, SectionId::g, no, diags);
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
  if (v2) r.stamps = stamps;
  return true;
}

}  // namespace bbx::parse::detail
