// UTC of the sample clock: every valid GPS record gives utc(fix) - (t_s(stamp) - stamp delay);
// the median is the offset, the spread and the stamp-delay spread its error.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "steps.hpp"

namespace bbx::event::detail {

namespace {

long long days_from_civil(int y, int m, int d) {
  const std::chrono::year_month_day ymd{std::chrono::year{y}, std::chrono::month{static_cast<unsigned>(m)},
                                        std::chrono::day{static_cast<unsigned>(d)}};
  return std::chrono::sys_days{ymd}.time_since_epoch().count();
}

void civil_from_days(long long z, int& y, int& m, int& d) {
  const std::chrono::year_month_day ymd{std::chrono::sys_days{std::chrono::days{z}}};
  y = static_cast<int>(ymd.year());
  m = static_cast<int>(static_cast<unsigned>(ymd.month()));
  d = static_cast<int>(static_cast<unsigned>(ymd.day()));
}

std::optional<double> epoch_s(std::string_view time, std::string_view date) {
  if (time.size() < 6 || date.size() != 6) return std::nullopt;
  try {
    const int hh = std::stoi(std::string(time.substr(0, 2)));
    const int mm = std::stoi(std::string(time.substr(2, 2)));
    const double ss = std::stod(std::string(time.substr(4)));
    const int dd = std::stoi(std::string(date.substr(0, 2)));
    const int mo = std::stoi(std::string(date.substr(2, 2)));
    const int yy = std::stoi(std::string(date.substr(4, 2)));
    if (hh > 23 || mm > 59 || ss >= 61.0 || dd < 1 || dd > 31 || mo < 1 || mo > 12) return std::nullopt;
    const auto days = days_from_civil(2000 + yy, mo, dd);
    return static_cast<double>(days) * 86400.0 + hh * 3600.0 + mm * 60.0 + ss;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace

UtcMap map_utc(std::span<const parse::GpsRecord> gps, const EventParams& p, double dt_s) {
  UtcMap m;
  std::vector<double> off;
  for (const auto& r : gps) {
    if (!r.valid_fix || !r.t_s || !std::isfinite(*r.t_s)) continue;
    const auto e = epoch_s(r.raw("utc_time"), r.raw("date"));
    if (e) off.push_back(*e - (*r.t_s - p.gps_stamp_delay_s));
  }
  if (off.empty()) return m;
  std::sort(off.begin(), off.end());
  const double med = off[off.size() / 2];
  std::vector<double> dev;
  for (double o : off) dev.push_back(std::abs(o - med));
  std::sort(dev.begin(), dev.end());
  const double spread = 1.4826 * dev[dev.size() / 2];
  m.available = true;
  m.offset_s = med;
  m.records = off.size();
  // Stamp-delay spread, record-to-record spread, and the sample quantisation (uniform).
  m.error_s = std::sqrt(p.gps_stamp_delay_sigma_s * p.gps_stamp_delay_sigma_s + spread * spread +
                        dt_s * dt_s / 12.0);
  return m;
}

std::optional<std::string> UtcMap::format(double t_s) const {
  if (!available) return std::nullopt;
  const double e = t_s + offset_s;
  const double day = std::floor(e / 86400.0);
  double sod = e - day * 86400.0;
  const long long ms_total = std::llround(sod * 1000.0);
  int y = 0, mo = 0, d = 0;
  civil_from_days(static_cast<long long>(day) + ms_total / 86400000, y, mo, d);
  const long long ms = ms_total % 86400000;
  return fmt::format("{:04d}-{:02d}-{:02d}T{:02d}:{:02d}:{:02d}.{:03d}Z", y, mo, d, ms / 3600000,
                     (ms / 60000) % 60, (ms / 1000) % 60, ms % 1000);
}

}  // namespace bbx::event::detail
