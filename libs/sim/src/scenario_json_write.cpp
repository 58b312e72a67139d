// Scenario JSON writer: every field, defaults included, so parse(to_json(s)) reproduces s.
#include <bbx/sim/scenario_json.hpp>

#include <nlohmann/json.hpp>

namespace bbx::sim {

namespace {

using nlohmann::json;

const char* face_name(Face f) {
  switch (f) {
    case Face::x_up: return "x_up";
    case Face::x_down: return "x_down";
    case Face::y_up: return "y_up";
    case Face::y_down: return "y_down";
    case Face::z_up: return "z_up";
    case Face::z_down: return "z_down";
  }
  return "z_up";
}

json vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }
json mat(const Eigen::Matrix3d& m) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < 3; ++i) rows.push_back(vec(m.row(i).transpose()));
  return rows;
}
json bytes(const std::array<std::uint8_t, 3>& b) { return json::array({b[0], b[1], b[2]}); }

}  // namespace

std::string scenario_to_json(const Scenario& s) {
  json j;
  j["name"] = s.name;
  j["description"] = s.description;
  j["seed"] = s.seed;
  j["initial"] = {{"heading_deg", s.initial_heading_deg}, {"pitch_deg", s.initial_pitch_deg},
                  {"roll_deg", s.initial_roll_deg}};
  j["body_from_mpu"] = mat(s.body_from_mpu);
  j["sensor"] = {{"accel_fs_code", s.sensor.accel_fs_code}, {"gyro_fs_code", s.sensor.gyro_fs_code},
                 {"dlpf_code", s.sensor.dlpf_code}, {"accel_dlpf_code", s.sensor.accel_dlpf_code},
                 {"smplrt_div", s.sensor.smplrt_div}, {"mag_output_bits", s.sensor.mag_output_bits},
                 {"mag_mode", s.sensor.mag_mode}};
  const DeviceErrors& e = s.errors;
  j["errors"] = {
      {"preset", "defaults"},
      {"gyro", {{"bias_rads", vec(e.gyro.bias_rads)},
                {"scale_misalignment", mat(e.gyro.scale_misalignment)},
                {"noise_density_dps_rthz", e.gyro.noise_density_dps_rthz},
                {"bias_random_walk_dps_rts", e.gyro.bias_random_walk_dps_rts},
                {"bias_tempco_dps_per_degC", vec(e.gyro.bias_tempco_dps_per_degC)},
                {"self_test_gain", vec(e.gyro.self_test_gain)}}},
      {"accel", {{"offset_mps2", vec(e.accel.offset_mps2)},
                 {"scale_misalignment", mat(e.accel.scale_misalignment)},
                 {"noise_density_g_rthz", e.accel.noise_density_g_rthz},
                 {"offset_random_walk_mps2_rts", e.accel.offset_random_walk_mps2_rts},
                 {"offset_tempco_mps2_per_degC", vec(e.accel.offset_tempco_mps2_per_degC)},
                 {"self_test_gain", vec(e.accel.self_test_gain)}}},
      {"mag", {{"hard_iron_uT", vec(e.mag.hard_iron_uT)}, {"soft_iron", mat(e.mag.soft_iron)},
               {"asa", bytes(e.mag.asa)}, {"noise_uT", e.mag.noise_uT},
               {"self_test_field_lsb16", vec(e.mag.self_test_field_lsb16)}}},
      {"factory_codes", {{"gyro", bytes(e.factory_codes.gyro)}, {"accel", bytes(e.factory_codes.accel)}}},
      {"temp_start_degC", e.temp_start_degC},
      {"temp_warmup_delta_degC", e.temp_warmup_delta_degC},
      {"temp_warmup_tau_s", e.temp_warmup_tau_s}};
  j["earth"] = {{"gravity_mps2", s.earth.gravity_mps2}, {"field_total_uT", s.earth.field_total_uT},
                {"inclination_deg", s.earth.inclination_deg},
                {"declination_deg", s.earth.declination_deg}};
  const GpsParams& g = s.gps;
  json fl = json::array();
  for (const FixLoss& f : g.fix_loss) fl.push_back({{"t_start_s", f.t_start_s}, {"t_end_s", f.t_end_s}});
  j["gps"] = {{"enabled", g.enabled}, {"rate_hz", g.rate_hz}, {"origin_lat_deg", g.origin_lat_deg},
              {"origin_lon_deg", g.origin_lon_deg}, {"origin_alt_m", g.origin_alt_m},
              {"utc_start", g.utc_start}, {"horizontal_sigma_m", g.horizontal_sigma_m},
              {"vertical_sigma_m", g.vertical_sigma_m},
              {"position_correlation_s", g.position_correlation_s},
              {"speed_sigma_mps", g.speed_sigma_mps}, {"velocity_sigma_mps", g.velocity_sigma_mps},
              {"satellites", g.satellites},
              {"hdop", g.hdop}, {"vdop", g.vdop}, {"pdop", g.pdop}, {"latency_s", g.latency_s},
              {"baud", g.baud}, {"fix_loss", fl}};
  json segs = json::array();
  for (const Segment& seg : s.segments) {
    json o;
    if (const auto* p = std::get_if<PoseSegment>(&seg)) {
      o = {{"type", "pose"}, {"duration_s", p->duration_s}, {"transition_s", p->transition_s},
           {"heading_deg", p->heading_deg}, {"pitch_deg", p->pitch_deg}, {"roll_deg", p->roll_deg}};
      if (p->face) o["face"] = face_name(*p->face);
      if (p->hold) o["hold"] = true;
    } else if (const auto* r = std::get_if<RotationSegment>(&seg)) {
      o = {{"type", "rotation"}, {"duration_s", r->duration_s}, {"axis_body", vec(r->axis_body)},
           {"rate_dps", r->rate_dps}, {"ramp_s", r->ramp_s}};
    } else if (const auto* rr = std::get_if<RandomRotationSegment>(&seg)) {
      o = {{"type", "random_rotation"}, {"duration_s", rr->duration_s},
           {"rms_rate_dps", rr->rms_rate_dps}, {"max_frequency_hz", rr->max_frequency_hz},
           {"components", rr->components}, {"seed", rr->seed}, {"ramp_s", rr->ramp_s}};
    } else if (const auto* t = std::get_if<TumbleSegment>(&seg)) {
      o = {{"type", "tumble"}, {"duration_s", t->duration_s}, {"spin_rate_dps", t->spin_rate_dps},
           {"tilt_max_deg", t->tilt_max_deg}, {"tilt_cycles", t->tilt_cycles}, {"ramp_s", t->ramp_s}};
    } else if (const auto* d = std::get_if<DriveSegment>(&seg)) {
      o = {{"type", "drive"}, {"duration_s", d->duration_s}, {"speed_end_kmh", d->speed_end_kmh},
           {"turn_deg", d->turn_deg}, {"slope_deg", d->slope_deg}};
    } else if (const auto* c = std::get_if<CrashSegment>(&seg)) {
      o = {{"type", "crash"},
           {"shape", c->shape == PulseShape::haversine   ? "haversine"
                     : c->shape == PulseShape::half_sine ? "half_sine"
                                                         : "recorded"},
           {"duration_s", c->duration_s}, {"pdof_deg", c->pdof_deg},
           {"yaw_change_deg", c->yaw_change_deg}, {"roll_deg", c->roll_deg},
           {"rotation_s", c->rotation_s}, {"stop_s", c->stop_s}};
      if (c->delta_v_kmh) o["delta_v_kmh"] = *c->delta_v_kmh;
      if (c->peak_g) o["peak_g"] = *c->peak_g;
      if (!c->recorded.empty()) {
        json rec = json::array();
        for (const auto& pt : c->recorded) rec.push_back({pt[0], pt[1]});
        o["recorded"] = rec;
      }
    }
    segs.push_back(o);
  }
  j["segments"] = segs;
  json vib = json::array();
  for (const Vibration& v : s.vibration) {
    vib.push_back({{"t_start_s", v.t_start_s}, {"t_end_s", v.t_end_s}, {"ramp_s", v.ramp_s},
                   {"engine_hz", v.engine_hz}, {"engine_accel_mps2", v.engine_accel_mps2},
                   {"road_accel_rms_mps2", v.road_accel_rms_mps2},
                   {"road_band_low_hz", v.road_band_low_hz}, {"road_band_high_hz", v.road_band_high_hz},
                   {"road_components", v.road_components}, {"axis_weights_ned", vec(v.axis_weights_ned)},
                   {"seed", v.seed}});
  }
  j["vibration"] = vib;
  json ev = json::array();
  static constexpr const char* kButtons[] = {"select", "up", "down", "left", "right"};
  for (const ScenarioEvent& e2 : s.events) {
    json o = {{"t_s", e2.t_s}, {"type", e2.kind == EventKind::serial ? "serial" : "button"}};
    if (e2.kind == EventKind::serial) {
      o["text"] = e2.text;
    } else {
      o["button"] = kButtons[static_cast<int>(e2.button)];
      o["hold_s"] = e2.hold_s;
    }
    ev.push_back(o);
  }
  j["events"] = ev;
  return j.dump(2) + "\n";
}

}  // namespace bbx::sim
