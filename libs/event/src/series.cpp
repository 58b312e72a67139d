#include "series.hpp"

#include "dlpf_table.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bbx::event::detail {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

std::size_t BodySeries::index(double t_s) const {
  if (f_body.empty()) return 0;
  const double x = std::round((t_s - t0_s) / dt_s);
  return static_cast<std::size_t>(std::clamp(x, 0.0, static_cast<double>(f_body.size() - 1)));
}

BodySeries make_series(std::span<const imu::ImuSample> s, const CaptureInfo& info,
                       const Eigen::Matrix3d& body_from_mpu, double clip_fraction) {
  BodySeries out;
  out.dt_s = info.sample_period_s;
  out.body_from_mpu = body_from_mpu;
  out.accel_delay_s = accel_dlpf(info.accel_dlpf_code).delay_ms / 1000.0;
  std::vector<const imu::ImuSample*> ok;
  for (const auto& x : s)
    if (std::isfinite(x.t_s) && (ok.empty() || x.t_s > ok.back()->t_s)) ok.push_back(&x);
  if (ok.empty()) return out;
  out.t0_s = ok.front()->t_s;
  const auto n = static_cast<std::size_t>(std::llround((ok.back()->t_s - out.t0_s) / out.dt_s)) + 1;
  out.f_mpu.assign(n, Eigen::Vector3d::Zero());
  out.w_body.assign(n, Eigen::Vector3d::Zero());
  out.near_fs.assign(n, {false, false, false});
  std::vector<bool> have(n, false);
  const double limit = clip_fraction * 32768.0;
  for (const imu::ImuSample* x : ok) {
    const auto k = static_cast<std::size_t>(std::llround((x->t_s - out.t0_s) / out.dt_s));
    if (k >= n) continue;
    have[k] = true;
    out.f_mpu[k] = x->accel_mps2;
    out.w_body[k] = body_from_mpu * x->gyro_rads;
    for (std::size_t a = 0; a < 3; ++a)
      out.near_fs[k][a] = std::abs(static_cast<double>(x->accel_raw.xyz[a])) >= limit;
  }
  // Slots without a sample: linear interpolation between neighbours (counted, reported).
  std::size_t last = 0;
  for (std::size_t k = 1; k < n; ++k) {
    if (!have[k]) continue;
    for (std::size_t j = last + 1; j < k; ++j) {
      const double f = static_cast<double>(j - last) / static_cast<double>(k - last);
      out.f_mpu[j] = out.f_mpu[last] + f * (out.f_mpu[k] - out.f_mpu[last]);
      out.w_body[j] = out.w_body[last] + f * (out.w_body[k] - out.w_body[last]);
      ++out.filled;
    }
    last = k;
  }
  out.f_body.resize(n);
  for (std::size_t k = 0; k < n; ++k) out.f_body[k] = body_from_mpu * out.f_mpu[k];
  return out;
}

GpsTrack::GpsTrack(std::span<const parse::GpsRecord> gps) {
  for (const auto& r : gps) {
    if (!r.valid_fix || !r.speed_knots || !r.fix_t_s || !std::isfinite(*r.fix_t_s)) continue;
    const double t = *r.fix_t_s;
    if (!fixes_.empty() && t <= fixes_.back().t_s) continue;
    fixes_.push_back({t, r.fix_t_sigma_s, *r.speed_knots * 1852.0 / 3600.0, r.course_deg});
  }
}

const GpsTrack::Fix* GpsTrack::before(double t_s) const {
  const auto it = std::upper_bound(fixes_.begin(), fixes_.end(), t_s,
                                   [](double t, const Fix& f) { return t < f.t_s; });
  return it == fixes_.begin() ? nullptr : &*(it - 1);
}

const GpsTrack::Fix* GpsTrack::after(double t_s) const {
  const auto it = std::lower_bound(fixes_.begin(), fixes_.end(), t_s,
                                   [](const Fix& f, double t) { return f.t_s < t; });
  return it == fixes_.end() ? nullptr : &*it;
}

std::optional<double> GpsTrack::speed_at(double t_s, double max_gap_s) const {
  const Fix* a = before(t_s);
  const Fix* b = after(t_s);
  if (a && b && b->t_s - a->t_s <= max_gap_s) {
    if (b->t_s == a->t_s) return a->speed_mps;
    return a->speed_mps + (b->speed_mps - a->speed_mps) * (t_s - a->t_s) / (b->t_s - a->t_s);
  }
  return std::nullopt;
}

std::optional<double> GpsTrack::course_at(double t_s, double max_gap_s) const {
  const Fix* a = before(t_s);
  const Fix* b = after(t_s);
  if (!a || !b || b->t_s - a->t_s > max_gap_s || !a->course_deg || !b->course_deg) return std::nullopt;
  double d = std::remainder(*b->course_deg - *a->course_deg, 360.0);
  const double f = b->t_s == a->t_s ? 0.0 : (t_s - a->t_s) / (b->t_s - a->t_s);
  double c = *a->course_deg + d * f;
  c = std::fmod(c + 360.0, 360.0);
  return c;
}

Eigen::Vector3d gravity_reference(const BodySeries& s, const GpsTrack& gps, double from_s,
                                  double to_s, double g_mps2) {
  const std::size_t k0 = s.index(from_s), k1 = s.index(to_s);
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  double lat = 0.0;
  std::size_t n = 0;
  for (std::size_t k = k0; k <= k1 && k < s.size(); ++k, ++n) {
    f += s.f_body[k];
    lat += gps.speed_at(s.t(k)).value_or(0.0) * s.w_body[k].z();
  }
  if (n == 0) return {0.0, 0.0, g_mps2};
  f /= static_cast<double>(n);
  lat /= static_cast<double>(n);
  double along = 0.0;
  const auto va = gps.speed_at(from_s), vb = gps.speed_at(to_s);
  if (va && vb && to_s > from_s) along = (*vb - *va) / (to_s - from_s);
  // Kinematic acceleration minus specific force is gravity (f = a - g).
  Eigen::Vector3d g = Eigen::Vector3d(along, lat, 0.0) - f;
  // Keep the magnitude physical: the direction is what the window measures.
  return g.norm() > 0.5 * g_mps2 ? Eigen::Vector3d(g.normalized() * g_mps2)
                                 : Eigen::Vector3d(0.0, 0.0, g_mps2);
}

Eigen::Quaterniond integrate_rotation(const BodySeries& s, std::size_t k0, std::size_t k1) {
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  for (std::size_t k = k0; k < k1 && k + 1 < s.size(); ++k) {
    const Eigen::Vector3d w = 0.5 * (s.w_body[k] + s.w_body[k + 1]) * s.dt_s;
    const double a = w.norm();
    if (a > 0.0) q = q * Eigen::Quaterniond(Eigen::AngleAxisd(a, w / a));
  }
  return q.normalized();
}

Eigen::Vector3d euler_zyx_deg(const Eigen::Matrix3d& r) {
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  const double pitch = -std::asin(std::clamp(r(2, 0), -1.0, 1.0));
  const double roll = std::atan2(r(2, 1), r(2, 2));
  return Eigen::Vector3d(yaw, pitch, roll) / kDeg;
}

}  // namespace bbx::event::detail
