// Section 8: calibration pictures. The magnetometer samples of this dump before and after the
// calibration, projected on the three planes of the AK8963 frame (a calibrated cloud is a sphere
// about the origin: circles of the local field's radius), and the factory record's six
// accelerometer poses before and after (each pose reads +-g on its vertical axis).
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include <bbx/calib/imu_model.hpp>
#include <bbx/imu/sample.hpp>
#include <bbx/imu/units.hpp>

#include "html.hpp"
#include "sections.hpp"

namespace bbx::report {
namespace {

constexpr std::uint32_t mag_unusable = imu::flag_mag_overflow | imu::flag_mag_not_ready;

std::string mag_pictures(const Evidence& e, const ReportParams& params, Figures& figures) {
  if (!e.calib.mag.calibrated)
    return "<p class=\"flag\">The magnetometer is not calibrated: the cloud before calibration is shown only.</p>\n";
  std::string out;
  const std::array<std::pair<int, int>, 3> planes{{{0, 1}, {0, 2}, {1, 2}}};
  const char* names = "xyz";
  for (const auto& [a, b] : planes) {
    std::vector<Point> pts;
    for (std::size_t i = 0; i < e.dump.imu.samples.size(); i += static_cast<std::size_t>(params.plot_decimation)) {
      const auto& raw = e.dump.imu.samples[i];
      if (raw.flags & mag_unusable) continue;
      pts.push_back({raw.mag_uT[a], raw.mag_uT[b], "before"});
      pts.push_back({e.samples[i].mag_uT[a], e.samples[i].mag_uT[b], "after"});
    }
    Plot p;
    p.id = fmt::format("plot-mag-{}{}", names[a], names[b]);
    p.title = fmt::format("Magnetometer, {}-{} plane", names[a], names[b]);
    p.width = 300;
    p.height = 300;
    const double radius = e.calib.mag.field_uT.value_or(0.0);
    // Equal scales: one span for both axes, about the middle of the points and the circle.
    double lo_a = -radius, hi_a = radius, lo_b = -radius, hi_b = radius;
    for (const auto& q : pts) lo_a = std::min(lo_a, q.x), hi_a = std::max(hi_a, q.x), lo_b = std::min(lo_b, q.y), hi_b = std::max(hi_b, q.y);
    const double half = std::max(hi_a - lo_a, hi_b - lo_b) * 0.55, ca = (lo_a + hi_a) / 2, cb = (lo_b + hi_b) / 2;
    p.x = {fmt::format("m{} (uT, AK8963 frame)", names[a]), std::pair{ca - half, ca + half}, false};
    p.y = {fmt::format("m{} (uT)", names[b]), std::pair{cb - half, cb + half}, false};
    p.layers.push_back(point_layer(pts, 2, 10.0));
    if (radius > 0.0) p.layers.push_back(circle_layer(0.0, 0.0, radius, fmt::format("field {:.1f} uT", radius)));
    out += figures.add(p, fmt::format("Every {}th usable sample of this dump (overflowed or not-ready samples left out). "
                                      "Calibrated samples of an ideal sensor lie on the sphere of the local field's "
                                      "radius about 0 (circle: {}); a drive on level ground covers only part of it. "
                                      "Equal scale on both axes.",
                                      params.plot_decimation,
                                      radius > 0.0 ? fmt::format("{:.1f} uT, the calibration's field", radius)
                                                   : std::string("not drawn, the calibration records no field")));
  }
  return out;
}

std::string accel_poses(const Evidence& e, Figures& figures) {
  if (!e.factory_inputs || !e.factory_inputs->six_point_mps2)
    return "<p class=\"flag\">No factory record with the six accelerometer poses (give --factory).</p>\n";
  const auto& r = *e.factory_inputs->six_point_mps2;
  const calib::ImuModel model(e.calib);
  const std::array<std::pair<const Eigen::Vector3d*, double>, 6> poses{
      {{&r.x_up, 1}, {&r.x_down, -1}, {&r.y_up, 1}, {&r.y_down, -1}, {&r.z_up, 1}, {&r.z_down, -1}}};
  const double g = imu::standard_gravity_mps2;
  std::vector<Point> pts;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const int axis = static_cast<int>(i / 2);
    const double expected = poses[i].second * g;
    const double before = (*poses[i].first)[axis];
    const double after = model.accel_mps2(*poses[i].first)[axis];
    pts.push_back({static_cast<double>(i + 1), (before - expected) / g * 1000.0, "before"});
    pts.push_back({static_cast<double>(i + 1), (after - expected) / g * 1000.0, "after"});
  }
  Plot p;
  p.id = "plot-accel-poses";
  p.title = "Accelerometer: the six factory poses";
  p.x = {"pose (1 x up, 2 x down, 3 y up, 4 y down, 5 z up, 6 z down)", std::pair{0.5, 6.5}, false, true};
  p.y = {"vertical-axis reading minus +-g (mg)", std::nullopt, true};
  p.height = 200;
  p.layers.push_back(rule_layer({0.0}, false, "ideal"));
  p.layers.push_back(point_layer(pts, 2, 60.0));
  return figures.add(p, "Each pose's vertical-axis reading minus the ideal +-1 g (9.80665 m/s^2), before and after "
                        "the calibration applied to this report. The factory record keeps only the vertical axis "
                        "of each pose.");
}

}  // namespace

std::string section_calibration(const Evidence& e, const ReportParams& params, Figures& figures) {
  std::string out = "<section id=\"calibration\"><h2>8. Calibration pictures</h2>\n";
  out += "<p>Calibration: " + esc(e.calib_source) + ".</p>\n";
  out += mag_pictures(e, params, figures);
  out += accel_poses(e, figures);
  return out + "</section>\n";
}

}  // namespace bbx::report
