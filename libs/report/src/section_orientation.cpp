// Section 7: orientation of the device over the whole recording, bbx-fuse's default filter next
// to the seed's Madgwick (docs/fusion.md). Angles are unwrapped (continuous through +-180 deg) so a
// turn is a slope, not a jump; the heading is magnetic (-yaw, docs/conventions.md "Euler angles").
#include <cmath>

#include <fmt/format.h>

#include "html.hpp"
#include "sections.hpp"

namespace bbx::report {
namespace {

/// Keeps successive angles within 180 deg of each other by adding multiples of 360.
class Unwrap {
 public:
  double operator()(double deg) {
    if (!started_) {
      started_ = true;
      offset_ = 0.0;
    } else {
      while (deg + offset_ - last_ > 180.0) offset_ -= 360.0;
      while (deg + offset_ - last_ < -180.0) offset_ += 360.0;
    }
    last_ = deg + offset_;
    return last_;
  }

 private:
  bool started_ = false;
  double offset_ = 0.0, last_ = 0.0;
};

}  // namespace

std::string section_orientation(const Evidence& e, const ReportParams& params, Figures& figures) {
  std::string out = "<section id=\"orientation\"><h2>7. Orientation over the whole recording</h2>\n";
  std::vector<Point> roll, pitch, heading;
  for (const FilterRun* f : {&e.default_filter, &e.seed_filter}) {
    if (!f->result) {
      out += "<p class=\"flag\">" + esc(f->name) + ": " + esc(f->problem) + "</p>\n";
      continue;
    }
    Unwrap r, h;
    const auto& s = f->result->samples;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double rd = r(s[i].euler.roll_deg), hd = h(-s[i].euler.yaw_deg);
      if (i % static_cast<std::size_t>(params.plot_decimation) != 0) continue;
      roll.push_back({s[i].t_s, rd, f->name});
      pitch.push_back({s[i].t_s, s[i].euler.pitch_deg, f->name});
      heading.push_back({s[i].t_s, hd, f->name});
    }
  }
  const double hz = 1.0 / (e.analysis.sample_period_s * params.plot_decimation);
  const auto add = [&](const char* id, const char* title, const char* y, const std::vector<Point>& pts) {
    Plot p;
    p.id = id;
    p.title = title;
    p.x = {"time on the dump clock t_s (s)", std::nullopt, false};
    p.y = {y, std::nullopt, false};
    p.height = 180;
    p.zoom = true;
    p.layers.push_back(line_layer(pts, 3));
    return figures.add(p, fmt::format("Plotted at {:g} Hz; every sample in orientation_bbx.csv and "
                                      "orientation_madgwick.csv. The seed's Madgwick starts from the identity "
                                      "and needs seconds to converge (thesis Fig. 4.12).", hz));
  };
  out += "<p>Device frame F (docs/conventions.md, thesis alignment), Z-Y-X Euler angles of nwu_from_f; "
         "MARG (accelerometer, gyroscope, magnetometer), calibrated as in section 3.</p>\n";
  out += add("plot-orientation-roll", "Roll of the device", "roll, unwrapped (deg)", roll);
  out += add("plot-orientation-pitch", "Pitch of the device", "pitch (deg)", pitch);
  out += add("plot-orientation-heading", "Magnetic heading of the device (-yaw)", "heading, unwrapped (deg)", heading);
  return out + "</section>\n";
}

}  // namespace bbx::report
