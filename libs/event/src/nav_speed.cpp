#include <bbx/event/nav_speed.hpp>

#include <cmath>
#include <exception>

#include <bbx/nav/dump_input.hpp>
#include <bbx/nav/query.hpp>

namespace bbx::event {

SpeedSeries speed_series(const nav::NavResult& result) {
  SpeedSeries s;
  s.t_s.reserve(result.smoothed.size());
  for (const auto& x : result.smoothed) {
    const auto v = nav::state_at(result, x.t_s);
    if (!v) continue;
    s.source = v->source;
    s.t_s.push_back(v->t_s);
    s.speed_kmh.push_back(v->speed_kmh);
    s.speed_sigma_kmh.push_back(v->speed_sigma_kmh);
  }
  return s;
}

NavSpeed checked_speed(const nav::NavResult& result) {
  NavSpeed out;
  SpeedSeries s = speed_series(result);
  for (std::size_t i = 0; i < s.t_s.size(); ++i)
    if (!std::isfinite(s.speed_kmh[i]) || !std::isfinite(s.speed_sigma_kmh[i])) {
      out.problem = "navigation gave a non-finite speed";
      return out;
    }
  if (s.t_s.size() < 2) {
    out.problem = "navigation gave fewer than 2 states";
    return out;
  }
  out.series = std::move(s);
  return out;
}

NavSpeed navigated_speed(std::span<const imu::ImuSample> samples, const parse::ParseResult& dump,
                         const vehicle::Mounting& mounting, const nav::NavParams& params) {
  if (!mounting.valid) return {{}, "no valid mounting"};
  try {
    return checked_speed(nav::navigate(nav::dump_nav_input(samples, dump, mounting.body_from_mpu).input, params));
  } catch (const std::exception& e) {
    return {{}, std::string("navigation failed: ") + e.what()};
  }
}

std::string speed_fallback_limitation(const NavSpeed& speed) {
  if (speed.problem.empty()) return {};
  return "speed: the 1 Hz GPS speed is used, because the GPS-aided inertial speed failed (" + speed.problem + ")";
}

}  // namespace bbx::event
