#include "broad_metric.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "broad_trial.hpp"

namespace bbx::bench {

BroadErrors broad_errors(const std::vector<Eigen::Quaterniond>& est,
                         const std::vector<Eigen::Quaterniond>& truth,
                         const std::vector<bool>& movement) {
  if (est.size() != truth.size() || movement.size() != truth.size())
    throw std::invalid_argument("broad_errors: lengths differ");
  constexpr double deg = 180.0 / 3.14159265358979323846;
  // ENU from NWU: +90 deg about z (north = NWU x becomes ENU y).
  const Eigen::Quaterniond enu_from_nwu(std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5));
  double st = 0.0, sh = 0.0, si = 0.0;
  BroadErrors r;
  for (std::size_t k = 0; k < est.size(); ++k) {
    if (!movement[k] || !truth[k].coeffs().allFinite()) continue;
    const Eigen::Quaterniond e = (enu_from_nwu * est[k]).normalized() * truth[k].normalized().conjugate();
    const double w = std::abs(e.w()), z = std::abs(e.z());
    const double total = 2.0 * std::acos(std::min(1.0, w));
    const double heading = 2.0 * std::atan2(z, w);  // = 2 atan|e_z / e_w| with the sign of w removed
    const double incl = 2.0 * std::acos(std::min(1.0, std::sqrt(w * w + z * z)));
    st += total * total;
    sh += heading * heading;
    si += incl * incl;
    ++r.scored;
  }
  if (r.scored == 0) throw std::runtime_error("broad_errors: no scored sample");
  const double n = static_cast<double>(r.scored);
  r.total_deg = std::sqrt(st / n) * deg;
  r.heading_deg = std::sqrt(sh / n) * deg;
  r.inclination_deg = std::sqrt(si / n) * deg;
  return r;
}

void print_trace(const BroadTrial& t, const std::vector<Eigen::Quaterniond>& est) {
  constexpr double deg = 180.0 / 3.14159265358979323846;
  const Eigen::Quaterniond enu_from_nwu(std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5));
  const auto step = static_cast<std::size_t>(t.sampling_rate_hz);
  std::printf("%s\n%7s %8s %8s %9s %9s %5s\n", t.name.c_str(), "t_s", "mag_uT", "dip_deg",
              "head_deg", "incl_deg", "moves");
  for (std::size_t k = 0; k < est.size(); k += step) {
    const auto& q = t.enu_from_sensor[k];
    if (!q.coeffs().allFinite()) continue;
    const Eigen::Vector3d m = q.normalized() * t.mag_uT[k];
    const Eigen::Quaterniond e = (enu_from_nwu * est[k]).normalized() * q.normalized().conjugate();
    const double w = e.w() < 0 ? -e.w() : e.w(), z = e.w() < 0 ? -e.z() : e.z();
    std::printf("%7.1f %8.2f %8.2f %9.2f %9.2f %5d\n", static_cast<double>(k) / t.sampling_rate_hz,
                m.norm(), std::atan2(-m.z(), std::hypot(m.x(), m.y())) * deg,
                2.0 * std::atan(z / w) * deg,
                2.0 * std::acos(std::min(1.0, std::sqrt(w * w + z * z))) * deg,
                static_cast<int>(t.movement[k]));
  }
}

}  // namespace bbx::bench
