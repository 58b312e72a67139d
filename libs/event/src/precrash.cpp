// Pre-crash tables (-5..0 s at 2 Hz, -20..0 s at 10 Hz) and the rollover table (-1..+5 s at
// 10 Hz): each value is the mean over the table step ending at the row time.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "steps.hpp"

namespace bbx::event::detail {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::Vector3d mean(const std::vector<Eigen::Vector3d>& v, std::size_t k0, std::size_t k1) {
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (std::size_t k = k0; k <= k1; ++k) m += v[k];
  return m / static_cast<double>(k1 - k0 + 1);
}

std::vector<PrecrashRow> table(const BodySeries& s, const GpsTrack& gps, const SpeedSeries& speed,
                               const EventParams& p, double tz, double span_s, double step_s) {
  std::vector<PrecrashRow> rows;
  const auto n = static_cast<int>(std::llround(span_s / step_s));
  for (int i = -n; i <= 0; ++i) {
    const double rel = step_s * i;
    const double t = tz + rel;
    if (t - step_s < s.t0_s || s.size() == 0) continue;  // before the recording
    // Trailing mean over (t - step, t]: no sample after the row time (row 0 holds no crash data).
    const std::size_t k1 = s.index(t), k0 = std::min(k1, s.index(t - step_s) + 1);
    PrecrashRow r;
    r.t_s = rel;
    const Eigen::Vector3d f = mean(s.f_body, k0, k1);
    r.accel_long_mps2 = f.x();
    r.accel_lat_mps2 = f.y();
    r.yaw_rate_dps = mean(s.w_body, k0, k1).z() / kDeg;
    r.speed_kmh = speed_kmh_at(gps, speed, t);
    if (r.speed_kmh && *r.speed_kmh >= p.heading_min_speed_kmh) r.heading_deg = gps.course_at(t);
    const Eigen::Vector2d tilt = tilt_deg(s, gps, t, p.gravity_mps2);
    r.roll_deg = tilt.x();
    r.pitch_deg = tilt.y();
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

std::optional<double> speed_kmh_at(const GpsTrack& gps, const SpeedSeries& speed, double t_s) {
  if (!speed.t_s.empty()) {
    const auto it = std::lower_bound(speed.t_s.begin(), speed.t_s.end(), t_s);
    if (it == speed.t_s.end() || it == speed.t_s.begin()) return std::nullopt;
    const auto i = static_cast<std::size_t>(it - speed.t_s.begin());
    const double f = (t_s - speed.t_s[i - 1]) / (speed.t_s[i] - speed.t_s[i - 1]);
    return speed.speed_kmh[i - 1] + f * (speed.speed_kmh[i] - speed.speed_kmh[i - 1]);
  }
  const auto v = gps.speed_at(t_s);
  if (!v) return std::nullopt;
  return *v * 3.6;
}

std::optional<double> speed_sigma_kmh_at(const SpeedSeries& speed, const EventParams& p, double t_s) {
  if (speed.t_s.empty()) return p.gps_speed_sigma_kmh;
  if (speed.speed_sigma_kmh.size() != speed.t_s.size()) return std::nullopt;
  const auto it = std::lower_bound(speed.t_s.begin(), speed.t_s.end(), t_s);
  if (it == speed.t_s.end() || it == speed.t_s.begin()) return std::nullopt;
  const auto i = static_cast<std::size_t>(it - speed.t_s.begin());
  return std::max(speed.speed_sigma_kmh[i - 1], speed.speed_sigma_kmh[i]);
}

Eigen::Vector2d tilt_deg(const BodySeries& s, const GpsTrack& gps, double t_s, double g_mps2) {
  const Eigen::Vector3d g = gravity_reference(s, gps, t_s - 0.5, t_s + 0.5, g_mps2);
  return {std::atan2(g.y(), g.z()) / kDeg, std::atan2(-g.x(), std::hypot(g.y(), g.z())) / kDeg};
}

void precrash_tables(const BodySeries& s, const GpsTrack& gps, const SpeedSeries& speed,
                     const EventParams& p, EventResult& e) {
  e.precrash_2hz = table(s, gps, speed, p, e.time_zero_s, 5.0, 0.5);
  e.precrash_10hz = table(s, gps, speed, p, e.time_zero_s, 20.0, 0.1);
  // Rollover: attitude from the quasi-static tilt at -1 s, then the gyro.
  const double t_start = e.time_zero_s - 1.0;
  if (t_start < s.t0_s || s.size() == 0) return;
  const Eigen::Vector2d tilt = tilt_deg(s, gps, t_start, p.gravity_mps2);
  Eigen::Quaterniond q = Eigen::AngleAxisd(tilt.y() * kDeg, Eigen::Vector3d::UnitY()) *
                         Eigen::AngleAxisd(tilt.x() * kDeg, Eigen::Vector3d::UnitX());
  const std::size_t k0 = s.index(t_start);
  const std::size_t k_end = s.index(e.time_zero_s + 5.0);
  double next = -1.0;
  for (std::size_t k = k0; k <= k_end; ++k) {
    const double rel = s.t(k) - e.time_zero_s;
    if (rel >= next - 1e-9) {
      e.rollover.push_back({std::round(rel * 10.0) / 10.0, euler_zyx_deg(q.toRotationMatrix()).z()});
      next = e.rollover.back().t_s + 0.1;
    }
    e.max_roll_rate_dps = std::max(e.max_roll_rate_dps, std::abs(s.w_body[k].x()) / kDeg);
    if (k + 1 < s.size()) {
      const Eigen::Vector3d w = 0.5 * (s.w_body[k] + s.w_body[k + 1]) * s.dt_s;
      const double a = w.norm();
      if (a > 0.0) q = (q * Eigen::Quaterniond(Eigen::AngleAxisd(a, w / a))).normalized();
    }
  }
}

}  // namespace bbx::event::detail
