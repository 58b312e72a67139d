// UTC of the sample clock: every valid GPS record pairs its fix time on the IMU time base
// (parse: fix_t_s) with its RMC date and time (parse: utc); a line through them maps t_s to UTC, its residual
// and the fix-time error are the mapping's error.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "steps.hpp"

namespace bbx::event::detail {

namespace {

void civil_from_days(long long z, int& y, int& m, int& d) {
  const std::chrono::year_month_day ymd{std::chrono::sys_days{std::chrono::days{z}}};
  y = static_cast<int>(ymd.year());
  m = static_cast<int>(static_cast<unsigned>(ymd.month()));
  d = static_cast<int>(static_cast<unsigned>(ymd.day()));
}

}  // namespace

UtcMap map_utc(std::span<const parse::GpsRecord> gps) {
  // Only the best fix-time source present is used (PPS over sentence stamps over record stamps).
  struct Point {
    double t_s, utc_s, sigma_s;
  };
  std::vector<Point> pts;
  auto best = parse::FixTimeSource::none;
  for (const auto& r : gps) {
    if (!r.valid_fix || !r.fix_t_s || !std::isfinite(*r.fix_t_s) || !r.utc) continue;
    if (best == parse::FixTimeSource::none || r.fix_time_source < best) {
      best = r.fix_time_source;
      pts.clear();
    }
    if (r.fix_time_source == best) pts.push_back({*r.fix_t_s, r.utc->epoch_s(), r.fix_t_sigma_s});
  }
  UtcMap m;
  if (pts.empty()) return m;
  // utc = offset + rate * t: the rate takes out the MPU clock's own error (datasheet +-1 %) when
  // the records span more than a few seconds; one outlier pass (a fix with a wrong time).
  const auto fit = [](const std::vector<Point>& v, double& offset, double& rate) {
    double tm = 0.0, um = 0.0;
    for (const Point& q : v) tm += q.t_s, um += q.utc_s - q.t_s;
    tm /= static_cast<double>(v.size());
    um /= static_cast<double>(v.size());
    double stt = 0.0, stu = 0.0;
    for (const Point& q : v) stt += (q.t_s - tm) * (q.t_s - tm), stu += (q.t_s - tm) * (q.utc_s - q.t_s - um);
    const double slope = stt > 25.0 ? stu / stt : 0.0;  // span of at least ~10 s
    rate = std::abs(slope) < 0.05 ? 1.0 + slope : 1.0;
    offset = um + tm - rate * tm;
  };
  const auto rms = [](const std::vector<Point>& v, double offset, double rate) {
    double r2 = 0.0;
    for (const Point& q : v) r2 += std::pow(q.utc_s - (offset + rate * q.t_s), 2);
    return std::sqrt(r2 / static_cast<double>(v.size()));
  };
  fit(pts, m.offset_s, m.rate);
  const double cut = std::max(0.05, 3.0 * rms(pts, m.offset_s, m.rate));
  std::erase_if(pts, [&](const Point& q) { return std::abs(q.utc_s - (m.offset_s + m.rate * q.t_s)) > cut; });
  if (pts.empty()) return m;
  fit(pts, m.offset_s, m.rate);
  std::vector<double> sig;
  for (const Point& q : pts) sig.push_back(q.sigma_s);
  std::sort(sig.begin(), sig.end());
  const double spread = rms(pts, m.offset_s, m.rate);
  m.available = true;
  m.records = pts.size();
  m.source = best;
  m.error_s = std::sqrt(sig[sig.size() / 2] * sig[sig.size() / 2] + spread * spread);
  return m;
}

std::optional<std::string> UtcMap::format(double t_s) const {
  if (!available) return std::nullopt;
  const double e = offset_s + rate * t_s;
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
