#include <bbx/event/part563.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

namespace bbx::event {

std::vector<std::string> Part563Params::validate() const {
  std::vector<std::string> e;
  auto need = [&](bool ok, const char* name) {
    if (!ok) e.push_back(fmt::format("{} must be > 0", name));
  };
  need(event_dv_kmh > 0.0, "event_dv_kmh");
  need(event_window_s > 0.0, "event_window_s");
  need(time_zero_dv_kmh > 0.0, "time_zero_dv_kmh");
  need(time_zero_long_window_s > 0.0, "time_zero_long_window_s");
  need(time_zero_lat_window_s > 0.0, "time_zero_lat_window_s");
  need(end_dv_kmh > 0.0, "end_dv_kmh");
  need(end_window_s > 0.0, "end_window_s");
  need(grid_s > 0.0, "grid_s");
  need(tolerance_mps > 0.0, "tolerance_mps");
  if (time_zero_lookback_s < 0.0) e.emplace_back("time_zero_lookback_s must be >= 0");
  return e;
}

DeltaVTrack::DeltaVTrack(double t_first_s, double dt_s, std::span<const double> a_long,
                         std::span<const double> a_lat)
    : t0_(t_first_s - 0.5 * dt_s), dt_(dt_s) {
  const std::size_t n = std::min(a_long.size(), a_lat.size());
  long_.assign(n + 1, 0.0);
  lat_.assign(n + 1, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    long_[k + 1] = long_[k] + a_long[k] * dt_s;
    lat_[k + 1] = lat_[k] + a_lat[k] * dt_s;
  }
}

double DeltaVTrack::end_s() const {
  return t0_ + dt_ * static_cast<double>(long_.empty() ? 0 : long_.size() - 1);
}

double DeltaVTrack::at(const std::vector<double>& v, double t_s) const {
  if (v.size() < 2) return v.empty() ? 0.0 : v.front();
  const double last = static_cast<double>(v.size() - 1);
  const double x = std::clamp((t_s - t0_) / dt_, 0.0, last);
  const auto k = std::min(static_cast<std::size_t>(x), v.size() - 2);
  const double f = x - static_cast<double>(k);
  return v[k] + (v[k + 1] - v[k]) * f;
}

std::vector<Part563Event> find_events(const DeltaVTrack& tr, const Part563Params& p) {
  if (const auto e = p.validate(); !e.empty()) throw std::invalid_argument(e.front());
  const double thr = p.event_dv_kmh / 3.6 - p.tolerance_mps;
  const double tz_thr = p.time_zero_dv_kmh / 3.6 + p.tolerance_mps;  // "over": beyond rounding
  const double end_thr = p.end_dv_kmh / 3.6 + p.tolerance_mps;
  const double stop = tr.end_s();
  std::vector<Part563Event> out;
  double search = tr.begin_s();
  // Grid index -> time, so that long runs do not accumulate rounding.
  auto grid = [&](double from, std::size_t i) { return from + p.grid_s * static_cast<double>(i); };
  while (true) {
    std::optional<Part563Event> ev;
    for (std::size_t i = 0;; ++i) {
      const double t = grid(search, i);
      if (t + p.event_window_s > stop + 1e-12) break;
      const double dl = tr.long_at(t + p.event_window_s) - tr.long_at(t);
      const double da = tr.lat_at(t + p.event_window_s) - tr.lat_at(t);
      if (std::abs(dl) >= thr || std::abs(da) >= thr) {
        Part563Event e;
        e.trigger_window_s = t;
        e.longitudinal = std::abs(dl) >= thr;
        e.lateral = std::abs(da) >= thr;
        ev = e;
        break;
      }
    }
    if (!ev) break;
    // Time zero: first point of the first short interval whose cumulative delta-V exceeds 0.8 km/h.
    const double from = std::max(search, ev->trigger_window_s - p.time_zero_lookback_s);
    bool found = false;
    for (std::size_t i = 0; !found; ++i) {
      const double t = grid(from, i);
      if (t > ev->trigger_window_s + p.event_window_s) break;
      const double wl = std::min(p.time_zero_long_window_s, stop - t);
      const double wa = std::min(p.time_zero_lat_window_s, stop - t);
      if (std::abs(tr.long_at(t + wl) - tr.long_at(t)) > tz_thr) {
        ev->time_zero_s = t;
        ev->time_zero_axis = "longitudinal";
        found = true;
      } else if (std::abs(tr.lat_at(t + wa) - tr.lat_at(t)) > tz_thr) {
        ev->time_zero_s = t;
        ev->time_zero_axis = "lateral";
        found = true;
      }
    }
    if (!found) {
      // Neither criterion met (e.g. a weak lateral pulse never gives 0.8 km/h in 5 ms): bbx rule,
      // the longitudinal criterion applied to the resultant.
      for (std::size_t i = 0; !found; ++i) {
        const double t = grid(from, i);
        if (t > ev->trigger_window_s + p.event_window_s) break;
        const double w = std::min(p.time_zero_long_window_s, stop - t);
        if (std::hypot(tr.long_at(t + w) - tr.long_at(t), tr.lat_at(t + w) - tr.lat_at(t)) > tz_thr) {
          ev->time_zero_s = t;
          ev->time_zero_axis = "resultant (bbx rule)";
          found = true;
        }
      }
      if (!found) {
        ev->time_zero_s = ev->trigger_window_s;
        ev->time_zero_axis = "trigger window";
      }
    }
    // The moment the event threshold is met inside the trigger window: the end comes after it.
    double met = ev->trigger_window_s + p.event_window_s;
    for (std::size_t i = 0;; ++i) {
      const double t = grid(ev->trigger_window_s, i);
      if (t > ev->trigger_window_s + p.event_window_s) break;
      if (std::abs(tr.long_at(t) - tr.long_at(ev->trigger_window_s)) >= thr ||
          std::abs(tr.lat_at(t) - tr.lat_at(ev->trigger_window_s)) >= thr) {
        met = t;
        break;
      }
    }
    // End: the moment the resultant delta-V over the preceding 20 ms drops to 0.8 km/h or less.
    ev->end_s = stop;
    for (std::size_t i = 0;; ++i) {
      const double t = grid(std::max(ev->time_zero_s + p.end_window_s, met), i);
      if (t > stop) break;
      const double dl = tr.long_at(t) - tr.long_at(t - p.end_window_s);
      const double da = tr.lat_at(t) - tr.lat_at(t - p.end_window_s);
      if (std::hypot(dl, da) <= end_thr) {
        ev->end_s = t;
        ev->end_found = true;
        break;
      }
    }
    out.push_back(*ev);
    if (!ev->end_found) break;
    search = ev->end_s;
  }
  return out;
}

}  // namespace bbx::event
