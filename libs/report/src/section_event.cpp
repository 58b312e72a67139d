// Section 4, one per event: the summary (as event.json), the delta-V table every 10 ms (as
// delta_v.csv) and the graphs of the acceleration pulse and of delta-V with its bounds band.
// Every number is wrapped in <span data-k="event.json key"> so the tests can compare it.
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "html.hpp"
#include "sections.hpp"

namespace bbx::report {
namespace {

/// The accelerometer's design range: the clip analysis's full scale, else the recording's
/// ACCEL_FS_SEL (+-2 g << code).
double design_range_g(const Evidence& e, const event::EventResult& ev) {
  return ev.clip.full_scale_g > 0.0 ? ev.clip.full_scale_g : 2.0 * (1 << e.capture.accel_fs_code);
}

std::string k(const std::string& key, const std::string& text) {
  return fmt::format("<span data-k=\"{}\">{}</span>", key, text);
}
std::string kv(const std::string& key, std::optional<double> v, int decimals) { return k(key, num(v, decimals)); }
std::string ki(const std::string& key, const event::Interval& i, int decimals) {
  return k(key, interval(i.lo, i.hi, decimals));
}

std::string dv_cell(const event::EventResult& ev, const char* axis, double value, const event::Interval& bounds) {
  const std::string max_key = fmt::format("dv_{}_max_kmh", axis), bounds_key = fmt::format("dv_{}_bounds_kmh", axis);
  if (!ev.clip.clipped) return kv(max_key, value, 2) + " km/h";
  return ki(bounds_key, bounds, 2) + " km/h (magnitude; accelerometer clipped: lower = recorded signal, upper = "
                                     "pulse model) &mdash; pulse-model estimate " + kv(max_key, value, 2);
}

std::string summary(const Evidence& e, const event::EventResult& ev) {
  const std::string id = fmt::format("event-{}-summary", ev.number);
  std::vector<KeyValue> rows;
  rows.push_back({"time zero (dump clock t_s)", "time_zero_s",
                  kv("time_zero_s", ev.time_zero_s, 3) + " s (" + esc(ev.time_zero_axis) + " criterion)"});
  rows.push_back({"time zero (UTC)", "time_zero_utc",
                  ev.time_zero_utc ? k("time_zero_utc", esc(*ev.time_zero_utc)) + " &plusmn; " +
                                         kv("time_zero_utc_error_s", ev.utc_error_s, 4) + " s (1-sigma)"
                                   : "<span class=\"flag\">not available (no timed GPS record)</span>"});
  rows.push_back({"end of event", "end_s",
                  kv("end_s", ev.end_s, 3) + " s" + (ev.end_found ? "" : " <span class=\"flag\">(end not found: end of data)</span>")});
  rows.push_back({"max delta-V longitudinal", "dv_long_max_kmh", dv_cell(ev, "long", ev.dv_long_max_kmh, ev.dv_long_bounds_kmh)});
  rows.push_back({"max delta-V lateral", "dv_lat_max_kmh", dv_cell(ev, "lat", ev.dv_lat_max_kmh, ev.dv_lat_bounds_kmh)});
  rows.push_back({"max delta-V resultant", "dv_resultant_max_kmh",
                  dv_cell(ev, "resultant", ev.dv_resultant_max_kmh, ev.dv_resultant_bounds_kmh)});
  rows.push_back({"time of max (resultant)", "time_of_max_ms", kv("time_of_max_ms", ev.time_of_max_ms, 0) + " ms after time zero"});
  rows.push_back({"PDOF", "pdof_deg", kv("pdof_deg", ev.pdof_deg, 1) + " deg (0 = from dead ahead, clockwise; docs/conventions.md)"});
  rows.push_back({"peak acceleration (horizontal)", "peak_accel_g",
                  kv("peak_accel_g", ev.peak_accel_g, 2) + " g" + (ev.clip.clipped ? " (lower bound: clipped)" : "")});
  rows.push_back({"pulse duration", "pulse_duration_ms", kv("pulse_duration_ms", ev.pulse_duration_ms, 0) + " ms"});
  rows.push_back({"speed at time zero", "speed_at_time_zero_kmh",
                  kv("speed_at_time_zero_kmh", ev.speed_at_time_zero_kmh, 2) + " &plusmn; " +
                      kv("speed_at_time_zero_sigma_kmh", ev.speed_at_time_zero_sigma_kmh, 2) + " km/h (1-sigma, " +
                      esc(e.analysis.speed_source) + ")"});
  rows.push_back({"GPS speed change", "gps_dv_kmh",
                  ev.gps.available ? k("gps_dv_kmh.value", num(ev.gps.value_kmh, 2)) + " &plusmn; " +
                                         k("gps_dv_kmh.uncertainty", num(ev.gps.uncertainty_kmh, 2)) + " km/h (1-sigma): " +
                                         esc(ev.gps.finding)
                                   : "<span class=\"flag\">not available</span> " + esc(ev.gps.finding)});
  rows.push_back({"device trigger", "device_trigger_s",
                  ev.device_trigger_s ? kv("device_trigger_s", ev.device_trigger_s, 3) + " s (" +
                                            kv("trigger_minus_time_zero_s", ev.trigger_minus_time_zero_s, 3) +
                                            " s after time zero)"
                                      : "<span class=\"flag\">no device trigger for this event</span>"});
  rows.push_back({"yaw / roll / pitch change", "yaw_change_deg",
                  kv("yaw_change_deg", ev.yaw_change_deg, 1) + " / " + kv("roll_change_deg", ev.roll_change_deg, 1) +
                      " / " + kv("pitch_change_deg", ev.pitch_change_deg, 1) + " deg"});
  rows.push_back({"clipping", "clipped",
                  ev.clip.clipped ? fmt::format("<span class=\"fail\">{} samples at or near full scale (+-{:g} g) from {} s</span>; {}",
                                                ev.clip.clipped_samples, design_range_g(e, ev),
                                                num(ev.clip.first_clipped_s, 3), esc(ev.clip.model))
                                  : "none"});
  std::string out = key_value_table(id, "event.json", rows);
  out.insert(out.find("<table") + 6, fmt::format(" data-event=\"{}\"", ev.number));
  return out + bullet_list(ev.findings);
}

std::string delta_v_table(const event::EventResult& ev) {
  Table t{fmt::format("event-{}-dv", ev.number), "Delta-V every 10 ms from time zero (km/h, body frame, signed)",
          "delta_v.csv", {{"class", "num"}, {"data-event", std::to_string(ev.number)}},
          {"t (ms)", "long", "lat", "resultant"}, {"t_ms", "dv_long_kmh", "dv_lat_kmh", "dv_resultant_kmh"}, {}};
  if (ev.clip.clipped) {
    for (const char* h : {"|long| lower", "|long| upper", "|lat| lower", "|lat| upper", "|res.| lower", "|res.| upper"})
      t.headers.emplace_back(h);
    for (const char* c : {"dv_long_lower_kmh", "dv_long_upper_kmh", "dv_lat_lower_kmh", "dv_lat_upper_kmh",
                          "dv_resultant_lower_kmh", "dv_resultant_upper_kmh"})
      t.columns.emplace_back(c);
  }
  for (const auto& r : ev.table) {
    std::vector<Cell> row{{num(r.t_ms, 0), ""}, {num(r.dv_long_kmh, 2), ""}, {num(r.dv_lat_kmh, 2), ""},
                          {num(r.dv_resultant_kmh, 2), ""}};
    if (ev.clip.clipped)
      for (const double v : {r.dv_long_lower_kmh, r.dv_long_upper_kmh, r.dv_lat_lower_kmh, r.dv_lat_upper_kmh,
                             r.dv_resultant_lower_kmh, r.dv_resultant_upper_kmh})
        row.push_back({num(v, 2), ""});
    t.rows.push_back(std::move(row));
  }
  return t.render();
}

/// Runs of samples at or near full scale on an accelerometer axis (the event analysis's own
/// criterion, EventParams::clip_fraction), as spans in ms relative to time zero.
std::vector<std::pair<double, double>> clipped_spans(const Evidence& e, const event::EventResult& ev, double from_ms,
                                                     double to_ms) {
  std::vector<std::pair<double, double>> spans;
  const double limit = e.event_params.clip_fraction * 32768.0, half_ms = 500.0 * e.analysis.sample_period_s;
  for (const auto& s : e.dump.imu.samples) {
    const double t_ms = (s.t_s - ev.time_zero_s) * 1000.0;
    if (!std::isfinite(t_ms) || t_ms < from_ms || t_ms > to_ms) continue;
    bool clipped = false;
    for (const auto v : s.accel_raw.xyz) clipped = clipped || std::abs(static_cast<double>(v)) >= limit;
    if (!clipped) continue;
    if (!spans.empty() && t_ms - half_ms <= spans.back().second + 1e-6) spans.back().second = t_ms + half_ms;
    else spans.emplace_back(t_ms - half_ms, t_ms + half_ms);
  }
  return spans;
}

std::string graphs(const Evidence& e, const event::EventResult& ev, Figures& figures) {
  const double ts_ms = e.analysis.sample_period_s * 1000.0;
  std::vector<Point> pulse;
  for (std::size_t i = 0; i < ev.accel_g.size(); ++i) {
    const double t_ms = (ev.nfp + static_cast<double>(i)) * ts_ms;
    pulse.push_back({t_ms, ev.accel_g[i][0], "longitudinal"});
    pulse.push_back({t_ms, ev.accel_g[i][1], "lateral"});
  }
  const double from_ms = ev.nfp * ts_ms, to_ms = ev.nlp * ts_ms;
  const double full_scale_g = design_range_g(e, ev);
  Plot p;
  p.id = fmt::format("plot-event-{}-pulse", ev.number);
  p.title = fmt::format("Event {}: acceleration pulse (vehicle frame)", ev.number);
  p.x = {"time from time zero (ms)", std::pair{from_ms, to_ms}, false};
  p.y = {"acceleration (g)", std::nullopt, true};
  p.zoom = true;
  const auto spans = clipped_spans(e, ev, from_ms, to_ms);
  if (!spans.empty()) p.layers.push_back(span_layer(spans, "clipped"));
  p.layers.push_back(rule_layer({full_scale_g, -full_scale_g}, false, "design range"));
  p.layers.push_back(line_layer(pulse));
  std::string out = figures.add(
      p, fmt::format("Recorded, gravity-compensated acceleration (563.8(b) export, {} ms samples). Dashed rules: the "
                     "accelerometer's design range +-{:g} g. Grey: samples at or near full scale (the signal is "
                     "clipped there). Drag to pan, scroll to zoom.",
                     ts_ms, full_scale_g));
  std::vector<Point> dv;
  std::vector<double> x, lo, hi;
  for (const auto& r : ev.table) {
    dv.push_back({r.t_ms, r.dv_long_kmh, "longitudinal"});
    dv.push_back({r.t_ms, r.dv_lat_kmh, "lateral"});
    dv.push_back({r.t_ms, r.dv_resultant_kmh, "resultant"});
    x.push_back(r.t_ms);
    lo.push_back(r.dv_resultant_lower_kmh);
    hi.push_back(r.dv_resultant_upper_kmh);
  }
  Plot d;
  d.id = fmt::format("plot-event-{}-dv", ev.number);
  d.title = fmt::format("Event {}: delta-V", ev.number);
  d.x = {"time from time zero (ms)", std::nullopt, true};
  d.y = {"delta-V (km/h)", std::nullopt, true};
  if (ev.clip.clipped) d.layers.push_back(band_layer(x, lo, hi, "resultant bounds"));
  d.layers.push_back(line_layer(dv, 2));
  out += figures.add(d, ev.clip.clipped ? "Signed components every 10 ms. Grey band: the interval of the resultant's "
                                          "magnitude (lower = recorded signal, upper = pulse model)."
                                        : "Signed components every 10 ms (not clipped: no bounds band).");
  return out;
}

}  // namespace

std::string section_event(const Evidence& e, const event::EventResult& ev, Figures& figures) {
  std::string out = fmt::format("<section class=\"event\" id=\"event-{0}\"><h2>4.{0} Event {0}</h2>\n", ev.number);
  out += summary(e, ev);
  out += delta_v_table(ev);
  out += graphs(e, ev, figures);
  return out + "</section>\n";
}

}  // namespace bbx::report
