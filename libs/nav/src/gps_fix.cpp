#include <bbx/nav/gps_fix.hpp>

#include <bbx/nav/geomagnetic.hpp>

namespace bbx::nav {
namespace {

constexpr double mps_per_knot = 1852.0 / 3600.0;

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
    // The RMC date + time as parse decoded them (parse::UtcStamp); for the field model only.
    if (r.utc) f.decimal_year = decimal_year(r.utc->year, r.utc->month, r.utc->day, r.utc->second_of_day);
    f.line = r.line;
    out.fixes.push_back(f);
  }
  return out;
}

}  // namespace bbx::nav
