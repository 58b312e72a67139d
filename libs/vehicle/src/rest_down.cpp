// "Down" from the accelerometer at rest: the specific force at rest is -g, i.e. it points up
// (docs/conventions.md "Sign of gravity").
#include <algorithm>
#include <cmath>
#include <numbers>

#include "estimate_parts.hpp"

namespace bbx::vehicle::detail {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

struct Window {
  Eigen::Vector3d up;  ///< unit
  double duration_s;
};

bool usable(const imu::ImuSample& s) {
  return std::isfinite(s.t_s) &&
         (s.flags & (imu::flag_accel_saturated | imu::flag_gyro_saturated)) == 0;
}
}  // namespace

GpsSpeed::GpsSpeed(std::span<const parse::GpsRecord> gps, const MountingParams& p)
    : max_gap_s_(p.gps_max_gap_s) {
  for (const parse::GpsRecord& r : gps) {
    if (!r.valid_fix || !r.speed_knots || !r.fix_t_s || !std::isfinite(*r.fix_t_s)) continue;
    const double t = *r.fix_t_s;
    if (!fixes_.empty() && t <= fixes_.back().t_s) continue;  // out of order: not used
    fixes_.push_back({t, *r.speed_knots * 1852.0 / 3600.0});
  }
}

std::optional<double> GpsSpeed::at(double t_s) const {
  const auto it = std::lower_bound(fixes_.begin(), fixes_.end(), t_s,
                                   [](const Fix& f, double t) { return f.t_s < t; });
  if (it != fixes_.end() && it != fixes_.begin()) {
    const Fix& b = *it;
    const Fix& a = *(it - 1);
    if (b.t_s - a.t_s <= max_gap_s_) {
      return a.speed_mps + (b.speed_mps - a.speed_mps) * (t_s - a.t_s) / (b.t_s - a.t_s);
    }
  }
  // Outside or in a gap: the nearest fix if close enough.
  double best = max_gap_s_;
  std::optional<double> v;
  for (auto j : {it, it == fixes_.begin() ? it : it - 1}) {
    if (j == fixes_.end()) continue;
    if (std::abs(j->t_s - t_s) <= best) {
      best = std::abs(j->t_s - t_s);
      v = j->speed_mps;
    }
  }
  return v;
}

std::optional<DownEstimate> estimate_down(std::span<const imu::ImuSample> s, const GpsSpeed& speed,
                                          const MountingParams& p, MountingEvidence& ev) {
  std::vector<Window> windows;
  std::size_t i = 0;
  while (i < s.size()) {
    if (!usable(s[i])) {
      ++i;
      continue;
    }
    const double t0 = s[i].t_s;
    std::size_t j = i;
    Eigen::Vector3d sa = Eigen::Vector3d::Zero(), sa2 = Eigen::Vector3d::Zero();
    Eigen::Vector3d sg = Eigen::Vector3d::Zero(), sg2 = Eigen::Vector3d::Zero();
    bool clean = true;
    while (j < s.size() && s[j].t_s < t0 + p.rest_window_s) {
      if (!usable(s[j])) clean = false;
      sa += s[j].accel_mps2;
      sa2 += s[j].accel_mps2.cwiseAbs2();
      sg += s[j].gyro_rads;
      sg2 += s[j].gyro_rads.cwiseAbs2();
      ++j;
    }
    const auto n = static_cast<double>(j - i);
    i = j;
    if (!clean || n < 10.0 || j >= s.size()) continue;
    const Eigen::Vector3d ma = sa / n;
    const Eigen::Vector3d va = (sa2 / n - ma.cwiseAbs2()).cwiseMax(0.0);
    const Eigen::Vector3d mg = sg / n;
    const Eigen::Vector3d vg = (sg2 / n - mg.cwiseAbs2()).cwiseMax(0.0);
    if (va.cwiseSqrt().maxCoeff() > p.rest_accel_std_max_mps2) continue;
    if (vg.cwiseSqrt().maxCoeff() > p.rest_gyro_std_max_rads) continue;
    if (std::abs(ma.norm() - p.gravity_mps2) > p.rest_norm_tolerance_mps2) continue;
    const std::optional<double> v = speed.at(t0 + 0.5 * p.rest_window_s);
    if (v && std::abs(*v) > p.rest_speed_max_mps) continue;
    windows.push_back({ma.normalized(), s[j - 1].t_s - t0});
  }
  if (windows.empty()) return std::nullopt;
  // Majority cluster: the window with the most neighbours within rest_cluster_deg is its centre.
  const double cos_lim = std::cos(p.rest_cluster_deg * kDeg);
  std::size_t best = 0, best_count = 0;
  for (std::size_t a = 0; a < windows.size(); ++a) {
    std::size_t c = 0;
    for (const Window& w : windows) if (windows[a].up.dot(w.up) >= cos_lim) ++c;
    if (c > best_count) {
      best_count = c;
      best = a;
    }
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> used;
  for (const Window& w : windows) {
    if (windows[best].up.dot(w.up) < cos_lim) {
      ++ev.rest_windows_rejected;
      continue;
    }
    sum += w.up;
    used.push_back(w.up);
    ev.rest_duration_s += w.duration_s;
  }
  ev.rest_windows = used.size();
  const Eigen::Vector3d up = sum.normalized();
  // Scatter of the windows' directions about the mean (rad^2 per window), over sqrt(n). Windows of
  // one stop are not independent (the same road tilt): the level-road term covers that.
  double s2 = 0.0;
  for (const Eigen::Vector3d& u : used) s2 += (u - up * up.dot(u)).squaredNorm();
  const auto n = static_cast<double>(used.size());
  const double sigma_rad = n > 1.0 ? std::sqrt(s2 / (n - 1.0) / n) : 0.0;
  return DownEstimate{-up, sigma_rad / kDeg};
}

}  // namespace bbx::vehicle::detail
