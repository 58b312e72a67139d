#include "format2.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <string>

#include <fmt/format.h>

#include <bbx/parse/grammar.hpp>

#include "lex.hpp"

namespace bbx::parse::detail {

namespace {

bool number(std::string_view tok, const FieldSpec& f, std::size_t line, char section,
            const DiagFn& diag, std::int64_t& v) {
  const NumStatus st = parse_typed(tok, f.type, v);
  if (st == NumStatus::ok) return true;
  (void)section;
  diag(Severity::error, st == NumStatus::not_a_number ? DiagKind::not_a_number : DiagKind::out_of_range,
       line, std::string(f.name),
       st == NumStatus::not_a_number ? fmt::format("{}: '{}' is not a decimal integer: rejected", f.name, tok)
                                     : fmt::format("{}: {} outside type {}: rejected", f.name, tok, type_name(f)));
  return false;
}

std::optional<std::int64_t> none_if_negative(std::int64_t v) {
  return v < 0 ? std::nullopt : std::optional<std::int64_t>(v);
}

}  // namespace

bool decode_gps_stamps(std::span<const std::string_view> tok, std::size_t line, const DiagFn& diag,
                       GpsStamps& out) {
  std::array<std::int64_t, gps_record_fields_v2.size()> v{};
  if (tok.size() != v.size()) return false;
  for (std::size_t k = 0; k < v.size(); ++k)
    if (!number(tok[k], gps_record_fields_v2[k], line, 'g', diag, v[k])) return false;
  out.sentences = static_cast<unsigned>(v[0]);
  out.rmc_sample = none_if_negative(v[1]);
  out.vtg_sample = none_if_negative(v[2]);
  out.gga_sample = none_if_negative(v[3]);
  out.gsa_sample = none_if_negative(v[4]);
  out.pps_sample = none_if_negative(v[5]);
  out.pps_offset_us = none_if_negative(v[6]);
  // The mask and the stamps must agree: a stamp without its bit (or the reverse) is damage.
  const bool agree = (out.rmc_sample.has_value() == ((out.sentences & gps_sentence_rmc) != 0)) &&
                     (out.vtg_sample.has_value() == ((out.sentences & gps_sentence_vtg) != 0)) &&
                     (out.gga_sample.has_value() == ((out.sentences & gps_sentence_gga) != 0)) &&
                     (out.gsa_sample.has_value() == ((out.sentences & gps_sentence_gsa) != 0)) &&
                     (out.pps_sample.has_value() == ((out.sentences & gps_sentence_pps) != 0)) &&
                     (out.pps_offset_us.has_value() == out.pps_sample.has_value());
  if (!agree) {
    diag(Severity::error, DiagKind::out_of_range, line, "sentences",
         fmt::format("sentences mask {} disagrees with the sample stamps present: rejected", out.sentences));
    return false;
  }
  return true;
}

bool decode_event_record(std::string_view p, std::size_t line, const DiagFn& diag, EventRecord& out) {
  std::array<std::string_view, event_record_fields.size()> tok;
  std::size_t n = 0, start = 0;
  for (std::size_t i = 0; i <= p.size(); ++i) {
    if (i == p.size() || p[i] == ' ') {
      if (n == tok.size() || i == start) {
        diag(Severity::error, DiagKind::field_count, line, "",
             fmt::format("expected {} single-space separated fields: rejected", tok.size()));
        return false;
      }
      tok[n++] = p.substr(start, i - start);
      start = i + 1;
    }
  }
  if (n != tok.size()) {
    diag(Severity::error, DiagKind::field_count, line, "",
         fmt::format("{} field(s), expected {}: rejected", n, tok.size()));
    return false;
  }
  constexpr std::size_t texts = 2;  // date, utc_time
  std::array<std::int64_t, event_record_fields.size() - texts> v{};
  for (std::size_t k = 0; k < v.size(); ++k)
    if (!number(tok[k], event_record_fields[k], line, 'e', diag, v[k])) return false;
  for (std::size_t k = v.size(); k < tok.size(); ++k) {
    const FieldSpec& f = event_record_fields[k];
    if (tok[k].size() > f.max_len || tok[k].find_first_of(",*") != std::string_view::npos) {
      diag(Severity::error, DiagKind::bad_text, line, std::string(f.name),
           fmt::format("{}: '{}' is not a token of at most {} characters: rejected", f.name, tok[k], f.max_len));
      return false;
    }
  }
  out.slot = static_cast<std::uint32_t>(v[0]);
  out.number = static_cast<std::uint32_t>(v[1]);
  out.trigger_source = static_cast<unsigned>(v[2]);
  out.lock_reason = static_cast<unsigned>(v[3]);
  out.delta_v_kmh = static_cast<double>(v[4]) / 10.0;
  out.peak_tilt_deg = static_cast<int>(v[5]);
  out.clipped_samples = static_cast<std::uint32_t>(v[6]);
  out.samples_written = static_cast<std::uint32_t>(v[7]);
  out.trigger_sample = static_cast<std::uint32_t>(v[8]);
  out.date = tok[9] == "-" ? std::string() : std::string(tok[9]);
  out.utc_time = tok[10] == "-" ? std::string() : std::string(tok[10]);
  out.line = line;
  return true;
}

void finish_events(EventLog& log, const DiagFn& diag) {
  std::stable_sort(log.records.begin(), log.records.end(),
                   [](const EventRecord& a, const EventRecord& b) { return a.slot < b.slot; });
  std::vector<EventRecord> kept;
  for (EventRecord& r : log.records) {
    if (!kept.empty() && kept.back().slot == r.slot) {
      diag(Severity::error, DiagKind::duplicate_sample, r.line, "slot",
           fmt::format("event slot {} already given at line {}: rejected", r.slot, kept.back().line));
      continue;
    }
    kept.push_back(std::move(r));
  }
  log.records = std::move(kept);
}

void apply_mag_not_new(std::vector<imu::ImuSample>& samples) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Eigen::Vector3d held(nan, nan, nan);
  for (imu::ImuSample& s : samples) {
    const auto& h = s.mag_raw.xyz;
    if (h[0] == mag_not_new_raw && h[1] == mag_not_new_raw && h[2] == mag_not_new_raw) {
      s.flags = (s.flags & ~static_cast<std::uint32_t>(imu::flag_mag_overflow)) | imu::flag_mag_not_ready;
      s.mag_uT = held;
    } else if ((s.flags & imu::flag_mag_overflow) == 0) {
      held = s.mag_uT;
    } else {
      held = Eigen::Vector3d(nan, nan, nan);  // after an overflow nothing fresh is known
    }
  }
}

}  // namespace bbx::parse::detail
