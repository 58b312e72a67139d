// One event in the vehicle frame: a = f + g_body(t) with g_body the gravity reference rotated by the
// gyro; the clipped axes reconstructed (clipping.cpp); three delta-V tracks (recorded = lower
// bound, model estimate, model upper bound); Part 563 times re-found on the estimate.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "clipping.hpp"
#include "steps.hpp"

namespace bbx::event::detail {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kG0 = 9.80665;
constexpr double kKmh = 3.6;

struct Tracks {
  DeltaVTrack rec, est, up;
};

Tracks make_tracks(double t0, double dt, const std::vector<Eigen::Vector3d>& rec,
                   const std::vector<Eigen::Vector3d>& est, const std::vector<Eigen::Vector3d>& up) {
  auto comp = [](const std::vector<Eigen::Vector3d>& v, int i) {
    std::vector<double> out(v.size());
    for (std::size_t k = 0; k < v.size(); ++k) out[k] = v[k](i);
    return out;
  };
  return {DeltaVTrack(t0, dt, comp(rec, 0), comp(rec, 1)), DeltaVTrack(t0, dt, comp(est, 0), comp(est, 1)),
          DeltaVTrack(t0, dt, comp(up, 0), comp(up, 1))};
}

void gps_check(const BodySeries& s, const GpsTrack& gps, const std::vector<Eigen::Vector3d>& a_body,
               std::size_t k0, const EventParams& p, EventResult& e) {
  const auto* fa = gps.before(e.time_zero_s);
  const auto* fb = gps.after(e.end_s);
  if (!fa || !fb || e.time_zero_s - fa->t_s > 1.5 || fb->t_s - e.end_s > 1.5) {
    e.gps.finding = "no valid GPS fix within 1.5 s before time zero and after the end of event";
    return;
  }
  // Inertial bridges from the fixes to time zero / end of event (body x before; |a_h| after,
  // where the car may spin or slide: the bridge is an interval there).
  auto a_at = [&](std::size_t k) {
    return k >= k0 && k - k0 < a_body.size() ? a_body[k - k0] : Eigen::Vector3d(s.f_body[k]);
  };
  double bridge_before = 0.0, bridge_after = 0.0;
  for (std::size_t k = s.index(fa->t_s); k < s.index(e.time_zero_s); ++k) bridge_before += a_at(k).x() * s.dt_s;
  for (std::size_t k = s.index(e.end_s); k < s.index(fb->t_s); ++k) bridge_after += a_at(k).head<2>().norm() * s.dt_s;
  const double sv = p.gps_speed_sigma_kmh / kKmh;
  const double dta = e.time_zero_s - fa->t_s, dtb = fb->t_s - e.end_s;
  const double before = fa->speed_mps + bridge_before;
  const double after = fb->speed_mps + 0.5 * bridge_after;
  const double var_b = sv * sv + std::pow(p.accel_offset_sigma_mps2 * dta, 2) +
                       std::pow(a_at(s.index(fa->t_s)).x() * fa->t_sigma_s, 2);
  const double var_a = sv * sv + std::pow(0.5 * bridge_after, 2) + std::pow(p.accel_offset_sigma_mps2 * dtb, 2);
  e.gps.available = true;
  e.gps.speed_before_kmh = before * kKmh;
  e.gps.speed_after_kmh = after * kKmh;
  e.gps.value_kmh = (before - after) * kKmh;
  e.gps.uncertainty_kmh = std::sqrt(var_b + var_a) * kKmh;
  // |v1| - |v2| <= |v1 - v2|: the GPS speed change is a lower bound of the resultant delta-V, and
  // equals it for a collinear impact.
  const double u = 2.0 * e.gps.uncertainty_kmh;
  const bool collinear = std::abs(std::sin(e.pdof_deg * kDeg)) < 0.17;
  const auto& b = e.dv_resultant_bounds_kmh;
  if (e.gps.value_kmh - u > b.hi) {
    e.gps.finding = fmt::format("DISAGREEMENT: GPS speed change {:.1f} +- {:.1f} km/h exceeds the inertial "
                                "upper bound {:.1f} km/h", e.gps.value_kmh, u, b.hi);
  } else if (collinear && e.gps.value_kmh + u < b.lo) {
    e.gps.finding = fmt::format("DISAGREEMENT: collinear impact, GPS speed change {:.1f} +- {:.1f} km/h "
                                "below the inertial lower bound {:.1f} km/h", e.gps.value_kmh, u, b.lo);
  } else {
    e.gps.finding = fmt::format("consistent: GPS speed change {:.1f} +- {:.1f} km/h (2 sigma) against "
                                "inertial [{:.1f}, {:.1f}] km/h{}", e.gps.value_kmh, u, b.lo, b.hi,
                                collinear ? "" : " (not collinear: GPS gives a lower bound only)");
  }
}

}  // namespace

GravityRef event_facts(const BodySeries& s, const GpsTrack& gps, const Part563Event& first,
                       const std::optional<GravityRef>& previous, const EventParams& p, EventResult& e) {
  const double tz1 = first.time_zero_s;
  // Gravity reference: a quiet window before time zero, or the previous event's reference carried
  // on by the gyro when that window overlaps the previous event.
  GravityRef ref;
  ref.k_ref = s.index(tz1 + p.gravity_window_end_s);
  // (GPS at 1 Hz cannot follow a post-crash slide, so its dv/dt is no kinematic reference there;
  // the gyro carries gravity over a few seconds with negligible drift.)
  if (previous && tz1 - previous->event_end_s < p.gravity_carry_s) {
    ref.k_ref = previous->k_ref;
    ref.g_body = previous->g_body;
  } else {
    ref.g_body = gravity_reference(s, gps, tz1 + p.gravity_window_start_s, tz1 + p.gravity_window_end_s,
                                   p.gravity_mps2);
  }
  const std::size_t k0 = std::max(ref.k_ref, s.index(tz1 - 0.2));
  const std::size_t k1 = s.index(std::max(first.end_s, tz1 + 0.3) + 0.5);
  // Gravity along the span (body frame): g(k) = q(k)^-1 g_ref, q integrated from k_ref.
  Eigen::Quaterniond q = integrate_rotation(s, ref.k_ref, k0);
  std::vector<Eigen::Vector3d> a_mpu;
  std::vector<std::array<bool, 3>> fs;
  const Eigen::Matrix3d mpu_from_body = s.body_from_mpu.transpose();
  for (std::size_t k = k0; k <= k1; ++k) {
    const Eigen::Vector3d g = q.conjugate() * ref.g_body;
    a_mpu.push_back(s.f_mpu[k] + mpu_from_body * g);
    fs.push_back(s.near_fs[k]);
    if (k + 1 < s.size()) {
      const Eigen::Vector3d w = 0.5 * (s.w_body[k] + s.w_body[k + 1]) * s.dt_s;
      const double a = w.norm();
      if (a > 0.0) q = (q * Eigen::Quaterniond(Eigen::AngleAxisd(a, w / a))).normalized();
    }
  }
  // Filter memory: samples within twice the accelerometer DLPF delay of a clipped run (at least
  // one) were mixed with the clipped input.
  const auto guard = static_cast<std::size_t>(std::max(1.0, std::ceil(2.0 * s.accel_delay_s / s.dt_s)));
  const Reconstruction rc = reconstruct(a_mpu, fs, s.dt_s, p.pulse_model_margin, guard);
  std::vector<Eigen::Vector3d> rec(a_mpu.size()), est(a_mpu.size()), up(a_mpu.size());
  for (std::size_t i = 0; i < a_mpu.size(); ++i) {
    rec[i] = s.body_from_mpu * a_mpu[i];
    est[i] = s.body_from_mpu * rc.estimate_mpu[i];
    up[i] = s.body_from_mpu * rc.upper_mpu[i];
  }
  const Tracks tr = make_tracks(s.t(k0), s.dt_s, rec, est, up);
  // Part 563 times on the compensated estimate; the first event found is this one.
  const auto refined = find_events(tr.est, p.part563);
  Part563Event ev = first;
  if (!refined.empty() && std::abs(refined.front().time_zero_s - tz1) < 0.2) {
    ev = refined.front();
  } else {
    e.findings.emplace_back("gravity-compensated record does not confirm the event: level-road values kept");
  }
  if (ev.end_s > tr.est.end_s() - 1e-9) ev.end_found = first.end_found && ev.end_s >= first.end_s;
  e.time_zero_s = ev.time_zero_s;
  e.time_zero_axis = ev.time_zero_axis;
  e.end_s = ev.end_s;
  e.end_found = ev.end_found;
  const double tz = ev.time_zero_s;
  // Delta-V table: every 10 ms to 250 ms, or to the end of event + 30 ms if shorter.
  const double table_end = std::min(0.250, ev.end_s - tz + 0.030);
  auto row = [&](double t) {
    DeltaVRow r;
    r.t_ms = std::round(t * 1000.0);
    const double l = tr.est.long_at(tz + t) - tr.est.long_at(tz), a = tr.est.lat_at(tz + t) - tr.est.lat_at(tz);
    const double l0 = tr.rec.long_at(tz + t) - tr.rec.long_at(tz), a0 = tr.rec.lat_at(tz + t) - tr.rec.lat_at(tz);
    const double l1 = tr.up.long_at(tz + t) - tr.up.long_at(tz), a1 = tr.up.lat_at(tz + t) - tr.up.lat_at(tz);
    r.dv_long_kmh = l * kKmh;
    r.dv_lat_kmh = a * kKmh;
    r.dv_resultant_kmh = std::hypot(l, a) * kKmh;
    r.dv_long_lower_kmh = l0 * kKmh;
    r.dv_lat_lower_kmh = a0 * kKmh;
    r.dv_resultant_lower_kmh = std::hypot(l0, a0) * kKmh;
    r.dv_long_upper_kmh = l1 * kKmh;
    r.dv_lat_upper_kmh = a1 * kKmh;
    r.dv_resultant_upper_kmh = std::hypot(l1, a1) * kKmh;
    return r;
  };
  for (int i = 0; 0.010 * i <= table_end + 1e-9; ++i) e.table.push_back(row(0.010 * i));
  // Maxima over 0-300 ms (or end + 30 ms if shorter), 1 ms grid, linear between knots.
  const double max_end = std::min(0.300, ev.end_s - tz + 0.030);
  DeltaVRow best, lo, hi;
  for (int i = 0; 0.001 * i <= max_end + 1e-9; ++i) {
    const DeltaVRow r = row(0.001 * i);
    if (r.dv_resultant_kmh > best.dv_resultant_kmh) best = r;
    if (std::abs(r.dv_long_kmh) > std::abs(e.dv_long_max_kmh)) e.dv_long_max_kmh = r.dv_long_kmh;
    if (std::abs(r.dv_lat_kmh) > std::abs(e.dv_lat_max_kmh)) e.dv_lat_max_kmh = r.dv_lat_kmh;
    lo.dv_resultant_lower_kmh = std::max(lo.dv_resultant_lower_kmh, r.dv_resultant_lower_kmh);
    lo.dv_long_lower_kmh = std::max(lo.dv_long_lower_kmh, std::abs(r.dv_long_lower_kmh));
    lo.dv_lat_lower_kmh = std::max(lo.dv_lat_lower_kmh, std::abs(r.dv_lat_lower_kmh));
    hi.dv_resultant_upper_kmh = std::max(hi.dv_resultant_upper_kmh, r.dv_resultant_upper_kmh);
    hi.dv_long_upper_kmh = std::max(hi.dv_long_upper_kmh, std::abs(r.dv_long_upper_kmh));
    hi.dv_lat_upper_kmh = std::max(hi.dv_lat_upper_kmh, std::abs(r.dv_lat_upper_kmh));
  }
  e.dv_resultant_max_kmh = best.dv_resultant_kmh;
  e.time_of_max_ms = best.t_ms;
  // Bounds (magnitudes): recorded and model, widened by 2 sigma of the gravity/offset residual
  // (grows with the duration) and of the accelerometer scale error (grows with the value).
  const double off_kmh = p.accel_offset_sigma_mps2 * std::max(max_end, 0.01) * kKmh;
  const auto widened = [&](double lo_kmh, double hi_kmh) {
    return Interval{std::max(0.0, lo_kmh - 2.0 * std::hypot(off_kmh, p.accel_scale_sigma * lo_kmh)),
                    hi_kmh + 2.0 * std::hypot(off_kmh, p.accel_scale_sigma * hi_kmh)};
  };
  e.dv_resultant_bounds_kmh = widened(lo.dv_resultant_lower_kmh, hi.dv_resultant_upper_kmh);
  e.dv_long_bounds_kmh = widened(lo.dv_long_lower_kmh, hi.dv_long_upper_kmh);
  e.dv_lat_bounds_kmh = widened(lo.dv_lat_lower_kmh, hi.dv_lat_upper_kmh);
  // PDOF: the force on the car is along its acceleration, so it comes from -dv.
  e.pdof_deg = std::atan2(-best.dv_lat_kmh, -best.dv_long_kmh) / kDeg;
  const std::size_t kz = s.index(tz), ke = s.index(ev.end_s);
  for (std::size_t k = kz; k <= ke && k - k0 < rec.size(); ++k)
    e.peak_accel_g = std::max(e.peak_accel_g, rec[k - k0].head<2>().norm() / kG0);
  e.pulse_duration_ms = (ev.end_s - tz) * 1000.0;
  const Eigen::Vector3d ypr = euler_zyx_deg(integrate_rotation(s, kz, ke).toRotationMatrix());
  e.yaw_change_deg = ypr.x();
  e.pitch_change_deg = ypr.y();
  e.roll_change_deg = ypr.z();
  // Clipping.
  e.clip.clipped = rc.clipped;
  e.clip.clipped_samples = rc.clipped_samples;
  if (rc.first_clipped) e.clip.first_clipped_s = s.t(k0 + *rc.first_clipped);
  e.clip.model = rc.model;
  if (rc.clipped) {
    e.clip.note = fmt::format("{} sample(s) at or near full scale: delta-V is an interval, lower = recorded "
                              "signal, upper = pulse model{}", rc.clipped_samples,
                              rc.fit_failed ? " (a model fit failed: upper bound unreliable)" : "");
  }
  // 563.8(b) acceleration export: -0.1 s .. +0.5 s around time zero (within the span).
  const double ts = s.dt_s;
  e.nfp = -static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(std::llround(0.1 / ts)), kz - k0));
  e.nlp = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(std::llround(0.5 / ts)), k1 - kz));
  for (int i = e.nfp; i <= e.nlp; ++i) {
    const Eigen::Vector3d& a = rec[static_cast<std::size_t>(static_cast<long>(kz - k0) + i)];
    e.accel_g.push_back({a.x() / kG0, a.y() / kG0, a.z() / kG0});
  }
  gps_check(s, gps, rec, k0, p, e);
  ref.event_end_s = e.end_s;
  return ref;
}

}  // namespace bbx::event::detail
