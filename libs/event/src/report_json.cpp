// event.json (keys documented in docs/bbx-event.md; the names are kept).
#include <bbx/event/report.hpp>

#include <nlohmann/json.hpp>

namespace bbx::event {

namespace {

using nlohmann::ordered_json;

template <class T>
ordered_json opt(const std::optional<T>& v) {
  return v ? ordered_json(*v) : ordered_json(nullptr);
}

double r3(double x) { return std::round(x * 1000.0) / 1000.0; }
// Times of a microsecond scale (the PPS-mapped UTC error): rounded to 1 us, never to 0 ms.
double r6(double x) { return std::round(x * 1e6) / 1e6; }

ordered_json mounting_json(const vehicle::Mounting& m) {
  ordered_json j;
  ordered_json rows = ordered_json::array();
  for (int i = 0; i < 3; ++i) rows.push_back({m.body_from_mpu(i, 0), m.body_from_mpu(i, 1), m.body_from_mpu(i, 2)});
  j["body_from_mpu"] = rows;
  j["uncertainty_deg"] = r3(m.uncertainty_deg);
  j["tilt_uncertainty_deg"] = r3(m.tilt_uncertainty_deg);
  j["heading_uncertainty_deg"] = r3(m.heading_uncertainty_deg);
  j["method"] = std::string(vehicle::to_string(m.method));
  j["valid"] = m.valid;
  const auto& e = m.evidence;
  j["evidence"] = {{"rest_windows", e.rest_windows}, {"rest_windows_rejected", e.rest_windows_rejected},
                   {"rest_duration_s", r3(e.rest_duration_s)}, {"gps_intervals", e.gps_intervals},
                   {"gps_intervals_skipped", e.gps_intervals_skipped},
                   {"excitation_mps2sq", r3(e.excitation_mps2sq)}, {"accel_scale", r3(e.accel_scale)},
                   {"residual_rms_mps2", r3(e.residual_rms_mps2)}};
  j["problems"] = m.problems;
  return j;
}

}  // namespace

std::string event_json(const Analysis& a) {
  ordered_json j;
  j["tool"] = "bbx-event";
  j["tool_version"] = a.tool_version;
  j["input_sha256"] = a.input_sha256;
  j["pdof_convention"] = "deg, direction the force comes from: 0 = from dead ahead, clockwise positive "
                         "(+90 = from the right, -90 = from the left, 180 = from behind)";
  j["frame"] = "SAE J670 body: x forward, y right, z down; delta-V signed in that frame";
  j["mounting"] = mounting_json(a.mounting);
  j["speed_source"] = a.speed_source;
  ordered_json events = ordered_json::array();
  for (const auto& e : a.events) {
    ordered_json x;
    x["number"] = e.number;
    x["time_zero_s"] = r3(e.time_zero_s);
    x["time_zero_axis"] = e.time_zero_axis;
    x["time_from_previous_s"] = e.time_from_previous_s ? ordered_json(r3(*e.time_from_previous_s)) : ordered_json(nullptr);
    x["time_zero_utc"] = opt(e.time_zero_utc);
    x["time_zero_utc_error_s"] = r6(e.utc_error_s);
    x["end_s"] = r3(e.end_s);
    x["end_found"] = e.end_found;
    x["device_trigger_s"] = opt(e.device_trigger_s);
    x["trigger_minus_time_zero_s"] = e.trigger_minus_time_zero_s ? ordered_json(r3(*e.trigger_minus_time_zero_s)) : ordered_json(nullptr);
    x["dv_long_max_kmh"] = r3(e.dv_long_max_kmh);
    x["dv_lat_max_kmh"] = r3(e.dv_lat_max_kmh);
    x["dv_resultant_max_kmh"] = r3(e.dv_resultant_max_kmh);
    x["time_of_max_ms"] = e.time_of_max_ms;
    x["time_of_max_interpolation"] = "1 ms grid, cumulative delta-V linear between half-sample knots";
    x["pdof_deg"] = r3(e.pdof_deg);
    x["peak_accel_g"] = r3(e.peak_accel_g);
    x["pulse_duration_ms"] = r3(e.pulse_duration_ms);
    x["yaw_change_deg"] = r3(e.yaw_change_deg);
    x["roll_change_deg"] = r3(e.roll_change_deg);
    x["pitch_change_deg"] = r3(e.pitch_change_deg);
    x["clipped"] = e.clip.clipped;
    x["first_clipped_s"] = opt(e.clip.first_clipped_s);
    x["clipped_samples"] = e.clip.clipped_samples;
    x["pulse_model"] = e.clip.model;
    x["dv_resultant_bounds_kmh"] = {r3(e.dv_resultant_bounds_kmh.lo), r3(e.dv_resultant_bounds_kmh.hi)};
    x["dv_long_bounds_kmh"] = {r3(e.dv_long_bounds_kmh.lo), r3(e.dv_long_bounds_kmh.hi)};
    x["dv_lat_bounds_kmh"] = {r3(e.dv_lat_bounds_kmh.lo), r3(e.dv_lat_bounds_kmh.hi)};
    x["gps_dv_kmh"] = e.gps.available ? ordered_json{{"value", r3(e.gps.value_kmh)}, {"uncertainty", r3(e.gps.uncertainty_kmh)},
                                                     {"speed_before_kmh", r3(e.gps.speed_before_kmh)},
                                                     {"speed_after_kmh", r3(e.gps.speed_after_kmh)}}
                                      : ordered_json(nullptr);
    x["gps_finding"] = e.gps.finding;
    x["speed_at_time_zero_kmh"] = e.speed_at_time_zero_kmh ? ordered_json(r3(*e.speed_at_time_zero_kmh)) : ordered_json(nullptr);
    x["speed_at_time_zero_sigma_kmh"] = e.speed_at_time_zero_sigma_kmh ? ordered_json(r3(*e.speed_at_time_zero_sigma_kmh)) : ordered_json(nullptr);
    x["max_roll_rate_dps"] = r3(e.max_roll_rate_dps);
    x["findings"] = e.findings;
    events.push_back(x);
  }
  j["events"] = events;
  j["limitations"] = a.limitations;
  return j.dump(2) + "\n";
}

}  // namespace bbx::event
