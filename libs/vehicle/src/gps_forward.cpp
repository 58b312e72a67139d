// "Forward" from the GPS: over each interval between two fixes the mean horizontal specific force
// (in the plane perpendicular to down) equals a_long x + a_lat y, with a_long = dv/dt from the two
// GPS speeds and a_lat the mean of v * yaw rate (gyro about down). Writing the plane as complex
// numbers (basis e1, e2 = down x e1), y = i x, so h_k = (a_long + i a_lat)_k e^{i phi}: the
// least-squares phase is arg sum h_k conj(a_k). A slope adds g sin(pitch) along x, which keeps the
// direction unless the car turns on a slope: the grade is removed with the gyro pitch (below).
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

#include <Eigen/Geometry>

#include "estimate_parts.hpp"

namespace bbx::vehicle::detail {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kG0 = 9.80665;
using C = std::complex<double>;
}  // namespace

std::optional<ForwardEstimate> estimate_forward(std::span<const imu::ImuSample> s,
                                                const GpsSpeed& speed,
                                                const Eigen::Vector3d& down_mpu,
                                                const MountingParams& p, MountingEvidence& ev) {
  // Any unit vector not parallel to down gives the plane basis.
  const Eigen::Vector3d ref = std::abs(down_mpu.x()) < 0.9 ? Eigen::Vector3d::UnitX()
                                                             : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = (ref - down_mpu * down_mpu.dot(ref)).normalized();
  const Eigen::Vector3d e2 = down_mpu.cross(e1);
  const auto& fixes = speed.fixes();
  struct Interval {
    C h;             ///< mean horizontal specific force (plane coordinates)
    C a;             ///< (dv/dt, mean v r)
    std::size_t i0;  ///< first sample
    std::size_t n;
  };
  std::vector<Interval> iv;
  // After a crash pulse the car may slide or spin (velocity not along x): intervals are skipped
  // until it has stopped, or for post_crash_skip_s.
  double skip_until = -std::numeric_limits<double>::infinity();
  const double max_rate = p.exclude_rate_dps * kDeg;
  for (std::size_t k = 0; k + 1 < fixes.size(); ++k) {
    const auto& fa = fixes[k];
    const auto& fb = fixes[k + 1];
    const double dt = fb.t_s - fa.t_s;
    if (fa.t_s < skip_until && fa.speed_mps < p.rest_speed_max_mps) skip_until = fa.t_s;
    if (dt > p.gps_max_gap_s || fa.t_s < skip_until) {
      ++ev.gps_intervals_skipped;
      continue;
    }
    auto it = std::lower_bound(s.begin(), s.end(), fa.t_s,
                               [](const imu::ImuSample& x, double t) { return x.t_s < t; });
    const auto i0 = static_cast<std::size_t>(it - s.begin());
    C h{0.0, 0.0};
    double lat = 0.0;
    std::size_t n = 0;
    bool clean = true;
    for (; it != s.end() && it->t_s < fb.t_s; ++it) {
      if ((it->flags & (imu::flag_accel_saturated | imu::flag_gyro_saturated |
                        imu::flag_index_gap)) != 0 ||
          it->accel_mps2.norm() > p.exclude_accel_g * kG0 || it->gyro_rads.norm() > max_rate) {
        if (it->accel_mps2.norm() > p.exclude_accel_g * kG0) skip_until = it->t_s + p.post_crash_skip_s;
        clean = false;
        break;
      }
      h += C(it->accel_mps2.dot(e1), it->accel_mps2.dot(e2));
      const double v = fa.speed_mps + (fb.speed_mps - fa.speed_mps) * (it->t_s - fa.t_s) / dt;
      lat += v * it->gyro_rads.dot(down_mpu);
      ++n;
    }
    // An interval with holes or a crash pulse is not used.
    if (!clean || n < 10) {
      ++ev.gps_intervals_skipped;
      continue;
    }
    const auto nd = static_cast<double>(n);
    iv.push_back({h / nd, C((fb.speed_mps - fa.speed_mps) / dt, lat / nd), i0, n});
  }
  ev.gps_intervals = iv.size();
  // A constant horizontal offset b (calibration residual, mean grade) is fitted too:
  // h_k = z a_k + b, solved by the centred regression z = sum (h - mean h) conj(a - mean a) / S.
  C a_mean{0.0, 0.0};
  for (const Interval& x : iv) a_mean += x.a;
  if (!iv.empty()) a_mean /= static_cast<double>(iv.size());
  double excitation = 0.0;
  for (const Interval& x : iv) excitation += std::norm(x.a - a_mean);
  ev.excitation_mps2sq = excitation;
  if (iv.size() < 4 || excitation < p.min_excitation_mps2sq) return std::nullopt;
  // Road grade adds g sin(pitch) along x; on a turn it would rotate the fit. Pitch is integrated
  // from the gyro about the current y axis, zero at every stop (the level-ground assumption of
  // "down"), and removed; two refinements converge.
  std::vector<double> grade(iv.size(), 0.0);
  C rot{1.0, 0.0};
  C z{1.0, 0.0};
  C b{0.0, 0.0};
  for (int pass = 0; pass < 3; ++pass) {
    C h_mean{0.0, 0.0};
    for (std::size_t k = 0; k < iv.size(); ++k) h_mean += iv[k].h - rot * grade[k];
    h_mean /= static_cast<double>(iv.size());
    C c{0.0, 0.0};
    for (std::size_t k = 0; k < iv.size(); ++k) c += (iv[k].h - rot * grade[k] - h_mean) * std::conj(iv[k].a - a_mean);
    if (std::abs(c) == 0.0) return std::nullopt;
    z = c / excitation;
    b = h_mean - z * a_mean;
    rot = z / std::abs(z);
    const Eigen::Vector3d x = rot.real() * e1 + rot.imag() * e2;
    const Eigen::Vector3d y = down_mpu.cross(x);
    double pitch = 0.0;
    std::size_t next = 0;
    double sum = 0.0;
    for (std::size_t i = 0; i < s.size() && next < iv.size(); ++i) {
      if (i > 0 && std::isfinite(s[i].t_s) && std::isfinite(s[i - 1].t_s)) {
        const double dt = s[i].t_s - s[i - 1].t_s;
        if (dt > 0.0 && dt < 0.1) pitch += s[i].gyro_rads.dot(y) * dt;
      }
      if (const auto v = speed.at(s[i].t_s); v && *v < p.rest_speed_max_mps) pitch = 0.0;
      if (i >= iv[next].i0) sum += p.gravity_mps2 * std::sin(pitch);
      if (i + 1 == iv[next].i0 + iv[next].n) {
        grade[next] = sum / static_cast<double>(iv[next].n);
        sum = 0.0;
        ++next;
      }
    }
  }
  const double scale = std::abs(z);
  double r2 = 0.0;
  for (std::size_t k = 0; k < iv.size(); ++k) r2 += std::norm(iv[k].h - rot * grade[k] - z * iv[k].a - b);
  const double dof = 2.0 * static_cast<double>(iv.size()) - 4.0;
  const double sigma_axis = std::sqrt(r2 / dof);  // per complex component
  ev.accel_scale = scale;
  ev.residual_rms_mps2 = sigma_axis;
  ev.horizontal_offset_mps2 = std::abs(b);
  // Phase error of the LS: sigma / (scale sqrt(sum |a - mean a|^2)).
  const double sigma_phi = sigma_axis / (scale * std::sqrt(excitation));
  ForwardEstimate f;
  f.forward_mpu = (rot.real() * e1 + rot.imag() * e2).normalized();
  f.sigma_deg = sigma_phi / kDeg;
  return f;
}

}  // namespace bbx::vehicle::detail
