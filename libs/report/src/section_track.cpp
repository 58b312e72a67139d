// Section 6: the path, in metres east/north of the navigation's origin (no map tiles: the
// document stays offline): the GPS-aided inertial track, the GPS fixes and each event's time zero.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include <bbx/nav/wgs84.hpp>

#include "html.hpp"
#include "sections.hpp"

namespace bbx::report {

std::string section_track(const Evidence& e, const ReportParams& params, Figures& figures) {
  std::string out = "<section id=\"track\"><h2>6. GPS track</h2>\n";
  if (!e.nav || !e.nav->has_origin)
    return out + "<p class=\"flag\">No valid GPS fix or no navigation: no track. " + esc(e.nav_problem) + "</p></section>\n";
  const nav::LocalFrame frame(e.nav->origin_lat_deg, e.nav->origin_lon_deg, e.nav->origin_alt_m);
  std::vector<Point> track, fixes, zero;
  const auto& sm = e.nav->smoothed;
  for (std::size_t i = 0; i < sm.size(); i += static_cast<std::size_t>(params.plot_decimation))
    track.push_back({sm[i].position_ned_m.y(), sm[i].position_ned_m.x(), "inertial track"});
  for (const auto& g : e.dump.gps.records) {
    if (!g.valid_fix || !g.lat_deg || !g.lon_deg) continue;
    const auto ned = frame.ned_m(*g.lat_deg, *g.lon_deg, g.altitude_m.value_or(e.nav->origin_alt_m));
    fixes.push_back({ned.y(), ned.x(), "GPS fix"});
  }
  for (const auto& ev : e.analysis.events)
    if (const auto* n = nav_sample_at(e, ev.time_zero_s))
      zero.push_back({n->position_ned_m.y(), n->position_ned_m.x(), "time zero"});
  // Equal metres per pixel on both axes: widen the narrower extent about its centre.
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  bool first = true;
  for (const auto* v : {&track, &fixes})
    for (const auto& p : *v) {
      x0 = first ? p.x : std::min(x0, p.x), x1 = first ? p.x : std::max(x1, p.x);
      y0 = first ? p.y : std::min(y0, p.y), y1 = first ? p.y : std::max(y1, p.y);
      first = false;
    }
  Plot p;
  p.id = "plot-track";
  p.title = "Path (east/north of the first fix)";
  p.width = 620;
  p.height = 420;
  const double m_per_px = std::max({(x1 - x0) / p.width, (y1 - y0) / p.height, 1e-3}) * 1.08;
  const double cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
  p.x = {"east (m)", std::pair{cx - m_per_px * p.width / 2, cx + m_per_px * p.width / 2}, false};
  p.y = {"north (m)", std::pair{cy - m_per_px * p.height / 2, cy + m_per_px * p.height / 2}, false};
  p.zoom = true;
  p.layers.push_back(line_layer(track, 2, true));
  p.layers.push_back(point_layer(fixes, 2, 25.0));
  Layer z = point_layer(zero, 2, 220.0);
  z.mark_props["filled"] = true;
  z.mark_props["shape"] = "cross";
  z.encoding.erase("shape");
  z.encoding["color"] = {{"value", "#000000"}};
  p.layers.push_back(z);
  out += figures.add(p, fmt::format("Origin {:.6f}, {:.6f} (WGS84). Line: GPS-aided inertial track; circles: GPS "
                                    "fixes; filled cross: time zero of each event. Equal scale on both axes.",
                                    e.nav->origin_lat_deg, e.nav->origin_lon_deg));
  return out + "</section>\n";
}

}  // namespace bbx::report
