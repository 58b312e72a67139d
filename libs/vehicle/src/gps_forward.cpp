// "Forward" from the GPS: over each interval between two fixes the mean horizontal specific force
// (in the plane perpendicular to down) equals a_long x + a_lat y, with a_long = dv/dt from the two
// GPS speeds and a_lat the mean of v * yaw rate (gyro about down). Writing the plane as complex
// numbers (basis e1, e2 = down x e1), y = i x, so h_k = (a_long + i a_lat)_k e^{i phi}: the
// least-squares phase is arg sum h_k conj(a_k). A slope adds g sin(pitch) along x, which keeps the
// direction (only the scale moves).
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include <Eigen/Geometry>

#include "estimate_parts.hpp"

namespace bbx::vehicle::detail {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kG0 = 9.80665;
using C = std::complex<double>;
}  // namespace

std::optional<ForwardEstimate> estimate_forward(std::span<const parse::ImuSample> s,
                                                const GpsSpeed& speed,
                                                const Eigen::Vector3d& down_mpu,
                                                const MountingParams& p, MountingEvidence& ev) {
  // Any unit vector not parallel to down gives the plane basis.
  const Eigen::Vector3d ref = std::abs(down_mpu.x()) < 0.9 ? Eigen::Vector3d::UnitX()
                                                             : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = (ref - down_mpu * down_mpu.dot(ref)).normalized();
  const Eigen::Vector3d e2 = down_mpu.cross(e1);
  const auto& fixes = speed.fixes();
  std::vector<C> hs, as;
  for (std::size_t k = 0; k + 1 < fixes.size(); ++k) {
    const auto& fa = fixes[k];
    const auto& fb = fixes[k + 1];
    const double dt = fb.t_s - fa.t_s;
    if (dt > p.gps_max_gap_s) {
      ++ev.gps_intervals_skipped;
      continue;
    }
    auto it = std::lower_bound(s.begin(), s.end(), fa.t_s,
                               [](const parse::ImuSample& x, double t) { return x.t_s < t; });
    C h{0.0, 0.0};
    double lat = 0.0;
    std::size_t n = 0;
    bool clean = true;
    for (; it != s.end() && it->t_s < fb.t_s; ++it) {
      if ((it->flags & (parse::flag_accel_saturated | parse::flag_gyro_saturated |
                        parse::flag_index_gap)) != 0 ||
          it->accel_mps2.norm() > p.exclude_accel_g * kG0) {
        clean = false;
        break;
      }
      h += C(it->accel_mps2.dot(e1), it->accel_mps2.dot(e2));
      const double v = fa.speed_mps + (fb.speed_mps - fa.speed_mps) * (it->t_s - fa.t_s) / dt;
      lat += v * it->gyro_rads.dot(down_mpu);
      ++n;
    }
    // Expect about dt * 100 samples; an interval with holes is not used.
    if (!clean || n < 10) {
      ++ev.gps_intervals_skipped;
      continue;
    }
    const auto nd = static_cast<double>(n);
    hs.push_back(h / nd);
    as.push_back(C((fb.speed_mps - fa.speed_mps) / dt, lat / nd));
  }
  C c{0.0, 0.0};
  double excitation = 0.0;
  for (std::size_t k = 0; k < hs.size(); ++k) {
    c += hs[k] * std::conj(as[k]);
    excitation += std::norm(as[k]);
  }
  ev.gps_intervals = hs.size();
  ev.excitation_mps2sq = excitation;
  if (hs.size() < 3 || excitation < p.min_excitation_mps2sq || std::abs(c) == 0.0) return std::nullopt;
  const C rot = c / std::abs(c);
  const double scale = std::abs(c) / excitation;
  double r2 = 0.0;
  for (std::size_t k = 0; k < hs.size(); ++k) r2 += std::norm(hs[k] - scale * rot * as[k]);
  const double dof = 2.0 * static_cast<double>(hs.size()) - 2.0;
  const double sigma_axis = std::sqrt(r2 / dof);  // per complex component
  ev.accel_scale = scale;
  ev.residual_rms_mps2 = sigma_axis;
  // Phase error of the weighted LS: sigma / (scale sqrt(sum |a|^2)).
  const double sigma_phi = sigma_axis / (scale * std::sqrt(excitation));
  ForwardEstimate f;
  f.forward_mpu = (rot.real() * e1 + rot.imag() * e2).normalized();
  f.sigma_deg = sigma_phi / kDeg;
  return f;
}

}  // namespace bbx::vehicle::detail
