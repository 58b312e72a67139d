#include <bbx/nav/query.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bbx::nav {
namespace {
constexpr double deg = 180.0 / std::numbers::pi;
}

std::optional<VehicleState> state_at(const NavResult& r, double t_s) {
  const auto& s = r.smoothed;
  if (s.empty() || !std::isfinite(t_s)) return std::nullopt;
  const auto it = std::lower_bound(s.begin(), s.end(), t_s, [](const NavSample& a, double t) { return a.t_s < t; });
  std::size_t i = static_cast<std::size_t>(it - s.begin());
  if (i == s.size() || (i > 0 && t_s - s[i - 1].t_s < s[i].t_s - t_s)) i = i == 0 ? 0 : i - 1;
  const double period = s.size() > 1 ? (s.back().t_s - s.front().t_s) / static_cast<double>(s.size() - 1) : 0.0;
  if (std::abs(s[i].t_s - t_s) > 0.5 * period + 1e-9) return std::nullopt;
  const NavSample& x = s[i];
  VehicleState v;
  v.t_s = x.t_s;
  v.speed_kmh = x.velocity_ned_mps.norm() * 3.6;
  v.speed_sigma_kmh = x.speed_sigma_mps * 3.6;
  const Eigen::Matrix3d R = x.ned_from_body.toRotationMatrix();
  const Eigen::Vector3d a = x.specific_force_body_mps2 + R.transpose() * Eigen::Vector3d(0, 0, r.gravity_mps2);
  v.accel_long_mps2 = a.x();
  v.accel_lat_mps2 = a.y();
  // Tilt error leaks gravity into the horizontal axes; the bias sigma adds to it.
  const double g = r.gravity_mps2;
  v.accel_long_sigma_mps2 = std::hypot(x.accel_bias_sigma_mps2.x(), g * x.pitch_sigma_deg / deg);
  v.accel_lat_sigma_mps2 = std::hypot(x.accel_bias_sigma_mps2.y(), g * x.roll_sigma_deg / deg);
  const double roll = x.roll_deg / deg, pitch = x.pitch_deg / deg;
  v.yaw_rate_dps = (x.rate_body_rads.y() * std::sin(roll) + x.rate_body_rads.z() * std::cos(roll)) /
                   std::max(std::cos(pitch), 1e-6) * deg;
  v.heading_deg = x.heading_deg;
  v.heading_sigma_deg = x.heading_sigma_deg;
  v.roll_deg = x.roll_deg;
  v.roll_sigma_deg = x.roll_sigma_deg;
  v.pitch_deg = x.pitch_deg;
  v.pitch_sigma_deg = x.pitch_sigma_deg;
  v.clipped = x.clipped;
  return v;
}

std::vector<VehicleState> state_table(const NavResult& r, double t0, double from_s, double to_s,
                                      double rate_hz) {
  std::vector<VehicleState> out;
  if (!(rate_hz > 0.0) || !(to_s >= from_s)) return out;
  const auto rows = static_cast<long>(std::floor((to_s - from_s) * rate_hz + 1e-9));
  for (long k = 0; k <= rows; ++k)
    if (auto v = state_at(r, t0 + from_s + static_cast<double>(k) / rate_hz)) out.push_back(*v);
  return out;
}

}  // namespace bbx::nav
