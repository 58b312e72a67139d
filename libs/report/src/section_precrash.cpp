// Section 5, one per event: the Part 563 pre-crash table (-5..0 s at 2 Hz, as precrash.csv) next
// to the GPS-aided inertial state at the same instants (as nav.csv), and graphs over -20..+5 s.
#include <cmath>

#include <fmt/format.h>

#include <bbx/nav/query.hpp>

#include "html.hpp"
#include "sections.hpp"

namespace bbx::report {

const nav::NavSample* nav_sample_at(const Evidence& e, double t_s) {
  if (!e.nav || e.nav->smoothed.empty()) return nullptr;
  const auto& s = e.nav->smoothed;
  std::size_t lo = 0, hi = s.size() - 1;
  if (t_s < s.front().t_s - e.analysis.sample_period_s || t_s > s.back().t_s + e.analysis.sample_period_s) return nullptr;
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (s[mid].t_s <= t_s ? lo : hi) = mid;
  }
  return std::abs(s[hi].t_s - t_s) < std::abs(s[lo].t_s - t_s) ? &s[hi] : &s[lo];
}

namespace {

std::string table(const Evidence& e, const event::EventResult& ev) {
  Table t{fmt::format("event-{}-precrash", ev.number),
          "Pre-crash, -5..0 s at 2 Hz (Part 563; each value the mean over the step ending at the row time)",
          "precrash.csv", {{"class", "num wide"}, {"data-event", std::to_string(ev.number)}, {"data-table", "2hz_5s"}},
          {"t (s)", "speed (km/h)", "a long (m/s^2)", "a lat (m/s^2)", "yaw rate (deg/s)", "heading (deg, true)",
           "roll (deg)", "pitch (deg)", "nav t_s (s)", "nav speed (km/h)", "nav speed 1-sigma", "nav heading (deg)",
           "nav roll (deg)", "nav pitch (deg)"},
          {"t_s", "speed_kmh", "accel_long_mps2", "accel_lat_mps2", "yaw_rate_dps", "heading_true_deg", "roll_deg",
           "pitch_deg", "nav:t_s", "nav:speed_kmh", "nav:speed_sigma_kmh", "nav:heading_deg", "nav:roll_deg",
           "nav:pitch_deg"},
          {}};
  for (const auto& r : ev.precrash_2hz) {
    std::vector<Cell> row{{num(r.t_s, 1), ""},
                          {num(r.speed_kmh, 1), r.speed_kmh ? "" : "flag"},
                          {num(r.accel_long_mps2, 3), ""},
                          {num(r.accel_lat_mps2, 3), ""},
                          {num(r.yaw_rate_dps, 2), ""},
                          {r.heading_deg ? num(r.heading_deg, 1) : "<span class=\"flag\">undefined (slow)</span>", ""},
                          {num(r.roll_deg, 1), ""},
                          {num(r.pitch_deg, 1), ""}};
    if (const auto* n = nav_sample_at(e, ev.time_zero_s + r.t_s)) {
      row.insert(row.end(), {{num(n->t_s, 2), ""},
                             {num(n->velocity_ned_mps.norm() * 3.6, 3), ""},
                             {num(n->speed_sigma_mps * 3.6, 3), ""},
                             {num(n->heading_deg, 4), ""},
                             {num(n->roll_deg, 4), ""},
                             {num(n->pitch_deg, 4), ""}});
    } else {
      for (int i = 0; i < 6; ++i) row.push_back({"<span class=\"flag\">no navigation</span>", ""});
    }
    t.rows.push_back(std::move(row));
  }
  return t.render();
}

struct Series {
  std::vector<Point> speed, heading, yaw_rate, tilt, accel;
  std::vector<double> t, speed_lo, speed_hi;
};

/// The GPS-aided inertial state every 50 ms over -20..+5 s (bbx::nav::state_table); without a
/// navigation, the event analysis's 10 Hz pre-crash table (GPS speed).
Series series(const Evidence& e, const event::EventResult& ev) {
  Series s;
  if (e.nav) {
    for (const auto& v : nav::state_table(*e.nav, ev.time_zero_s, -20.0, 5.0, 20.0)) {
      const double t = v.t_s - ev.time_zero_s;
      s.speed.push_back({t, v.speed_kmh, "inertial (nav)"});
      s.t.push_back(t);
      s.speed_lo.push_back(v.speed_kmh - 2.0 * v.speed_sigma_kmh);
      s.speed_hi.push_back(v.speed_kmh + 2.0 * v.speed_sigma_kmh);
      s.heading.push_back({t, v.heading_deg, "inertial (nav)"});
      s.yaw_rate.push_back({t, v.yaw_rate_dps, "inertial (nav)"});
      s.tilt.push_back({t, v.roll_deg, "roll"});
      s.tilt.push_back({t, v.pitch_deg, "pitch"});
      if (!v.clipped) {  // a clipped sample's acceleration is not a measurement
        s.accel.push_back({t, v.accel_long_mps2, "longitudinal"});
        s.accel.push_back({t, v.accel_lat_mps2, "lateral"});
      }
    }
    return s;
  }
  for (const auto& r : ev.precrash_10hz) {
    if (r.speed_kmh) s.speed.push_back({r.t_s, *r.speed_kmh, "GPS interpolated"});
    s.yaw_rate.push_back({r.t_s, r.yaw_rate_dps, "gyro"});
    s.tilt.push_back({r.t_s, r.roll_deg, "roll"});
    s.tilt.push_back({r.t_s, r.pitch_deg, "pitch"});
    s.accel.push_back({r.t_s, r.accel_long_mps2, "longitudinal"});
    s.accel.push_back({r.t_s, r.accel_lat_mps2, "lateral"});
  }
  return s;
}

Plot plot(const event::EventResult& ev, const std::string& what, const std::string& title, const std::string& y) {
  Plot p;
  p.id = fmt::format("plot-event-{}-{}", ev.number, what);
  p.title = fmt::format("Event {}: {}", ev.number, title);
  p.x = {"time from time zero (s)", std::pair{-20.0, 5.0}, false};
  p.y = {y, std::nullopt, false};
  p.height = 170;
  return p;
}

std::string graphs(const Evidence& e, const event::EventResult& ev, Figures& figures) {
  const Series s = series(e, ev);
  std::vector<Point> gps_speed, gps_course;
  for (const auto& g : e.dump.gps.records) {
    if (!g.valid_fix || !g.fix_t_s) continue;
    const double t = *g.fix_t_s - ev.time_zero_s;
    if (t < -20.0 || t > 5.0) continue;
    if (g.speed_kmh) gps_speed.push_back({t, *g.speed_kmh, "GPS fix"});
    if (g.course_deg && g.speed_kmh && *g.speed_kmh >= e.event_params.heading_min_speed_kmh)
      gps_course.push_back({t, *g.course_deg, "GPS course"});
  }
  std::string out;
  Plot speed = plot(ev, "speed", "speed", "speed (km/h)");
  speed.y.zero = true;
  if (!s.t.empty()) speed.layers.push_back(band_layer(s.t, s.speed_lo, s.speed_hi, "2-sigma"));
  speed.layers.push_back(line_layer(s.speed, 3));
  speed.layers.push_back(point_layer(gps_speed, 3, 30.0));
  out += figures.add(speed, "Line: GPS-aided inertial speed (RTS smoothed), grey band its 2-sigma; points: GPS fixes "
                            "(RMC speed at the fix time on the sample clock).");
  Plot heading = plot(ev, "heading", "heading", "heading, true north (deg)");
  if (!s.heading.empty()) heading.layers.push_back(line_layer(s.heading, 3));
  heading.layers.push_back(point_layer(gps_course, 3, 30.0));
  out += figures.add(heading, fmt::format("Line: inertial heading; points: GPS course over ground (shown at "
                                          "{:g} km/h and above).", e.event_params.heading_min_speed_kmh));
  Plot yaw = plot(ev, "yawrate", "yaw rate", "yaw rate (deg/s, + right)");
  yaw.layers.push_back(line_layer(s.yaw_rate, 3));
  out += figures.add(yaw, "Heading rate about the vehicle's down axis (+ = turning right).");
  Plot tilt = plot(ev, "tilt", "roll and pitch", "angle (deg)");
  tilt.layers.push_back(line_layer(s.tilt, 3));
  out += figures.add(tilt, "Vehicle roll (+ right side down) and pitch (+ nose up), SAE body frame.");
  Plot accel = plot(ev, "accel", "longitudinal and lateral acceleration", "acceleration (m/s^2)");
  accel.layers.push_back(line_layer(s.accel, 3));
  out += figures.add(accel, "Kinematic acceleration along the vehicle's x (forward) and y (right) axes; samples "
                            "with a clipped accelerometer are left out.");
  return out;
}

}  // namespace

std::string section_precrash(const Evidence& e, const event::EventResult& ev, Figures& figures) {
  std::string out =
      fmt::format("<section class=\"precrash\" id=\"precrash-{0}\"><h2>5.{0} Pre-crash, event {0}</h2>\n", ev.number);
  if (ev.precrash_2hz.empty()) out += "<p class=\"flag\">The recording does not reach 5 s before time zero.</p>\n";
  else out += table(e, ev);
  if (!e.nav) out += "<p class=\"flag\">" + esc(e.nav_problem) + ": graphs from the event analysis's 10 Hz table.</p>\n";
  out += graphs(e, ev, figures);
  return out + "</section>\n";
}

}  // namespace bbx::report
