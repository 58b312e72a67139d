#include <bbx/nav/gps_fix.hpp>

#include <charconv>
#include <string_view>

#include <bbx/nav/geomagnetic.hpp>

namespace bbx::nav {
namespace {

constexpr double mps_per_knot = 1852.0 / 3600.0;

std::optional<int> digits(std::string_view s, std::size_t at, std::size_t n) {
  if (s.size() < at + n) return std::nullopt;
  int v = 0;
  const auto r = std::from_chars(s.data() + at, s.data() + at + n, v);
  if (r.ec != std::errc() || r.ptr != s.data() + at + n) return std::nullopt;
  return v;
}

// RMC date ddmmyy and time hhmmss.sss -> decimal year (two-digit year: 20yy).
std::optional<double> record_year(const parse::GpsRecord& r) {
  const std::string_view date = r.raw("date"), time = r.raw("utc_time");
  const auto dd = digits(date, 0, 2), mm = digits(date, 2, 2), yy = digits(date, 4, 2);
  if (!dd || !mm || !yy || *mm < 1 || *mm > 12 || *dd < 1 || *dd > 31) return std::nullopt;
  double sod = 0.0;
  const auto hh = digits(time, 0, 2), mi = digits(time, 2, 2), ss = digits(time, 4, 2);
  if (hh && mi && ss) sod = *hh * 3600.0 + *mi * 60.0 + *ss;
  return decimal_year(2000 + *yy, *mm, *dd, sod);
}

}  // namespace

GpsFixes gps_fixes(std::span<const parse::GpsRecord> records) {
  GpsFixes out;
  for (const auto& r : records) {
    if (!r.t_s || !r.fix_t_s) {
      ++out.untimed;
      continue;
    }
    GpsFix f;
    f.t_record_s = *r.t_s;
    f.t_fix_s = *r.fix_t_s;
    f.epoch_coherent = r.fix_time_source != parse::FixTimeSource::record_stamp;
    f.valid = r.valid_fix;
    f.lat_deg = r.lat_deg;
    f.lon_deg = r.lon_deg;
    f.alt_m = r.altitude_m;
    if (r.speed_knots) f.speed_mps = *r.speed_knots * mps_per_knot;
    f.course_deg = r.course_deg;
    f.hdop = r.hdop;
    f.vdop = r.vdop;
    f.satellites = r.satellites;
    f.decimal_year = record_year(r);
    f.line = r.line;
    out.fixes.push_back(f);
  }
  return out;
}

}  // namespace bbx::nav
