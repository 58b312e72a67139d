// The g records after the section: ring placement, NMEA text decoded to numbers, and each
// message's time on the IMU time base (through its mpu_address).
#include <algorithm>
#include <string>

#include <fmt/format.h>

#include "gps_decode.hpp"
#include "section_logs.hpp"

namespace bbx::parse::detail {

void finish_gps(ParseResult& r, std::vector<GpsRecord> gps, std::size_t end_line,
                std::optional<std::int64_t> imu_trigger_position, Diags& diags) {
  GpsLog& L = r.gps;
  const NamedRecord& h = L.header;
  const DiagFn diag = section_diag_fn(diags, SectionId::g);
  L.ring = ring_from_header(h, h.begin_line, diag);
  const Placement pl = place_section(gps, h, L.ring, end_line, r.counts.g, SectionId::g,
                                     "messages kept in address order", diags);
  L.chronological = pl.chronological;
  L.expected_records = pl.expected;
  L.missing_records = pl.missing;
  const auto field_pos = [](std::string_view name) {
    return *field_index(gps_record_fields, name) - gps_first_text_field;
  };
  const ImuLog& imu = r.imu;
  const auto period_us = imu.header.integer("sample_period_us");
  for (GpsRecord& rec : gps) {
    const auto txt = [&](std::string_view name) -> const std::string& {
      return rec.text[field_pos(name)];
    };
    const auto warn = [&](std::string_view name) {
      diags.add(Severity::warning, DiagKind::bad_text, rec.line, SectionId::g, std::string(name),
                fmt::format("{}: '{}' does not decode (raw text kept)", name, txt(name)));
    };
    rec.valid_fix = txt("status") == "A";
    if (!txt("latitude").empty() || !txt("lat_hemisphere").empty()) {
      rec.lat_deg = decode_nmea_angle(txt("latitude"), txt("lat_hemisphere"), 2, 'N', 'S');
      if (!rec.lat_deg) warn("latitude");
    }
    if (!txt("longitude").empty() || !txt("lon_hemisphere").empty()) {
      rec.lon_deg = decode_nmea_angle(txt("longitude"), txt("lon_hemisphere"), 3, 'E', 'W');
      if (!rec.lon_deg) warn("longitude");
    }
    const auto number = [&](std::string_view name, std::optional<double>& out) {
      if (txt(name).empty()) return;
      out = decode_nmea_number(txt(name));
      if (!out) warn(name);
    };
    number("speed_knots", rec.speed_knots);
    number("course_deg", rec.course_deg);
    number("pdop", rec.pdop);
    number("hdop", rec.hdop);
    number("vdop", rec.vdop);
    number("speed_kmh", rec.speed_kmh);
    number("altitude", rec.altitude_m);
    // Before its first fix a receiver may send the time without the date: no stamp, no warning.
    if (!txt("date").empty() && !txt("utc_time").empty()) {
      rec.utc = decode_nmea_utc(txt("date"), txt("utc_time"));
      if (!rec.utc) warn(decode_nmea_utc(txt("date"), "000000") ? "utc_time" : "date");
    }
    if (!txt("satellites").empty()) {
      // NMEA zero-pads the satellite count ("09"): digits only, at most 2.
      const std::string& sat = txt("satellites");
      if (sat.size() <= 2 &&
          std::all_of(sat.begin(), sat.end(), [](char ch) { return ch >= '0' && ch <= '9'; })) {
        rec.satellites = std::stoi(sat);
      } else {
        warn("satellites");
      }
    }
    if (rec.mpu_address && imu.chronological && imu.ring && period_us) {
      const auto p = ring_position(*imu.ring, *rec.mpu_address);
      const auto last = ring_position(*imu.ring, *imu.ring->last_address);
      if (p && *p <= *last) {
        rec.t_s = static_cast<double>(*p - imu_trigger_position.value_or(0)) *
                  static_cast<double>(*period_us) / 1e6;
      }
    }
  }
  assign_fix_times(gps, r.format_version, imu.header.integer("first_sample_number"),
                   imu_trigger_position, period_us);
  L.records = std::move(gps);
}

}  // namespace bbx::parse::detail
