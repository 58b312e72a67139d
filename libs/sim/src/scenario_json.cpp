#include <bbx/sim/scenario_json.hpp>

#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "json_reader.hpp"

namespace bbx::sim {

namespace {

using detail::json;
using detail::parse_segment;
using detail::Reader;

void parse_errors(const json& j, const std::string& path, const std::string& source,
                  DeviceErrors& e) {
  if (j.is_string()) {
    const std::string preset = j.get<std::string>();
    if (preset == "defaults") e = DeviceErrors{};
    else if (preset == "ideal") e = DeviceErrors::ideal();
    else throw ScenarioError(source, path, "must be \"defaults\", \"ideal\" or an object");
    return;
  }
  Reader r(j, path, source);
  std::string preset = "defaults";
  r.string("preset", preset);
  if (preset == "defaults") e = DeviceErrors{};
  else if (preset == "ideal") e = DeviceErrors::ideal();
  else r.fail(r.at("preset"), "must be defaults or ideal");
  if (const json* g = r.find("gyro")) {
    Reader q(*g, r.at("gyro"), source);
    q.vector3("bias_rads", e.gyro.bias_rads);
    q.matrix3("scale_misalignment", e.gyro.scale_misalignment);
    q.number("noise_density_dps_rthz", e.gyro.noise_density_dps_rthz);
    q.number("bias_random_walk_dps_rts", e.gyro.bias_random_walk_dps_rts);
    q.vector3("bias_tempco_dps_per_degC", e.gyro.bias_tempco_dps_per_degC);
    q.vector3("self_test_gain", e.gyro.self_test_gain);
    q.done();
  }
  if (const json* a = r.find("accel")) {
    Reader q(*a, r.at("accel"), source);
    q.vector3("offset_mps2", e.accel.offset_mps2);
    q.matrix3("scale_misalignment", e.accel.scale_misalignment);
    q.number("noise_density_g_rthz", e.accel.noise_density_g_rthz);
    q.number("offset_random_walk_mps2_rts", e.accel.offset_random_walk_mps2_rts);
    q.vector3("offset_tempco_mps2_per_degC", e.accel.offset_tempco_mps2_per_degC);
    q.vector3("self_test_gain", e.accel.self_test_gain);
    q.done();
  }
  if (const json* m = r.find("mag")) {
    Reader q(*m, r.at("mag"), source);
    q.vector3("hard_iron_uT", e.mag.hard_iron_uT);
    q.matrix3("soft_iron", e.mag.soft_iron);
    q.bytes3("asa", e.mag.asa);
    q.number("noise_uT", e.mag.noise_uT);
    q.vector3("self_test_field_lsb16", e.mag.self_test_field_lsb16);
    q.done();
  }
  if (const json* f = r.find("factory_codes")) {
    Reader q(*f, r.at("factory_codes"), source);
    q.bytes3("gyro", e.factory_codes.gyro);
    q.bytes3("accel", e.factory_codes.accel);
    q.done();
  }
  r.number("temp_start_degC", e.temp_start_degC);
  r.number("temp_warmup_delta_degC", e.temp_warmup_delta_degC);
  r.number("temp_warmup_tau_s", e.temp_warmup_tau_s);
  r.done();
}

Scenario parse_root(const json& j, const std::string& source) {
  Scenario s;
  Reader r(j, "", source);
  r.string("name", s.name);
  r.string("description", s.description);
  r.unsigned64("seed", s.seed);
  if (const json* init = r.find("initial")) {
    Reader q(*init, "/initial", source);
    q.number("heading_deg", s.initial_heading_deg);
    q.number("pitch_deg", s.initial_pitch_deg);
    q.number("roll_deg", s.initial_roll_deg);
    q.done();
  }
  r.matrix3("body_from_mpu", s.body_from_mpu);
  if (const json* sen = r.find("sensor")) {
    Reader q(*sen, "/sensor", source);
    q.integer("accel_fs_code", s.sensor.accel_fs_code);
    q.integer("gyro_fs_code", s.sensor.gyro_fs_code);
    q.integer("dlpf_code", s.sensor.dlpf_code);
    q.integer("accel_dlpf_code", s.sensor.accel_dlpf_code);
    q.integer("smplrt_div", s.sensor.smplrt_div);
    q.integer("mag_output_bits", s.sensor.mag_output_bits);
    q.integer("mag_mode", s.sensor.mag_mode);
    q.done();
  }
  if (const json* err = r.find("errors")) parse_errors(*err, "/errors", source, s.errors);
  if (const json* ea = r.find("earth")) {
    Reader q(*ea, "/earth", source);
    q.number("gravity_mps2", s.earth.gravity_mps2);
    q.number("field_total_uT", s.earth.field_total_uT);
    q.number("inclination_deg", s.earth.inclination_deg);
    q.number("declination_deg", s.earth.declination_deg);
    q.done();
  }
  if (const json* g = r.find("gps")) {
    Reader q(*g, "/gps", source);
    GpsParams& p = s.gps;
    q.boolean("enabled", p.enabled);
    q.number("rate_hz", p.rate_hz);
    q.number("origin_lat_deg", p.origin_lat_deg);
    q.number("origin_lon_deg", p.origin_lon_deg);
    q.number("origin_alt_m", p.origin_alt_m);
    q.string("utc_start", p.utc_start);
    q.number("horizontal_sigma_m", p.horizontal_sigma_m);
    q.number("vertical_sigma_m", p.vertical_sigma_m);
    q.number("position_correlation_s", p.position_correlation_s);
    q.number("speed_sigma_mps", p.speed_sigma_mps);
    q.number("velocity_sigma_mps", p.velocity_sigma_mps);
    q.integer("satellites", p.satellites);
    q.number("hdop", p.hdop);
    q.number("vdop", p.vdop);
    q.number("pdop", p.pdop);
    q.number("latency_s", p.latency_s);
    q.integer("baud", p.baud);
    if (const json* fl = q.find("fix_loss")) {
      if (!fl->is_array()) q.fail("/gps/fix_loss", "must be an array");
      for (std::size_t i = 0; i < fl->size(); ++i) {
        Reader e((*fl)[i], "/gps/fix_loss/" + std::to_string(i), source);
        FixLoss f;
        e.number("t_start_s", f.t_start_s);
        e.number("t_end_s", f.t_end_s);
        e.done();
        p.fix_loss.push_back(f);
      }
    }
    q.done();
  }
  if (const json* segs = r.find("segments")) {
    if (!segs->is_array()) r.fail("/segments", "must be an array");
    for (std::size_t i = 0; i < segs->size(); ++i) {
      s.segments.push_back(parse_segment((*segs)[i], "/segments/" + std::to_string(i), source));
    }
  }
  if (const json* vib = r.find("vibration")) {
    if (!vib->is_array()) r.fail("/vibration", "must be an array");
    for (std::size_t i = 0; i < vib->size(); ++i) {
      Reader q((*vib)[i], "/vibration/" + std::to_string(i), source);
      Vibration v;
      q.number("t_start_s", v.t_start_s);
      q.number("t_end_s", v.t_end_s);
      q.number("ramp_s", v.ramp_s);
      q.number("engine_hz", v.engine_hz);
      q.number("engine_accel_mps2", v.engine_accel_mps2);
      q.number("road_accel_rms_mps2", v.road_accel_rms_mps2);
      q.number("road_band_low_hz", v.road_band_low_hz);
      q.number("road_band_high_hz", v.road_band_high_hz);
      q.integer("road_components", v.road_components);
      q.vector3("axis_weights_ned", v.axis_weights_ned);
      q.unsigned64("seed", v.seed);
      q.done();
      s.vibration.push_back(v);
    }
  }
  if (const json* ev = r.find("events")) {
    if (!ev->is_array()) r.fail("/events", "must be an array");
    for (std::size_t i = 0; i < ev->size(); ++i) {
      const std::string p = "/events/" + std::to_string(i);
      Reader q((*ev)[i], p, source);
      ScenarioEvent e;
      q.number("t_s", e.t_s);
      std::string type = "serial";
      q.string("type", type);
      if (type == "serial") e.kind = EventKind::serial;
      else if (type == "button") e.kind = EventKind::button;
      else q.fail(p + "/type", "must be serial or button");
      q.string("text", e.text);
      std::string button = "select";
      q.string("button", button);
      if (button == "select") e.button = Button::select;
      else if (button == "up") e.button = Button::up;
      else if (button == "down") e.button = Button::down;
      else if (button == "left") e.button = Button::left;
      else if (button == "right") e.button = Button::right;
      else q.fail(p + "/button", "must be select, up, down, left or right");
      q.number("hold_s", e.hold_s);
      q.done();
      s.events.push_back(e);
    }
  }
  r.done();
  const std::vector<std::string> problems = s.validate();
  if (!problems.empty()) {
    const std::string& first = problems.front();
    const auto colon = first.find(": ");
    throw ScenarioError(source, first.substr(0, colon), first.substr(colon + 2));
  }
  return s;
}

}  // namespace

Scenario parse_scenario_json(std::string_view text, const std::string& source) {
  json j;
  try {
    j = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    throw ScenarioError(source, fmt::format("byte {}", e.byte), "invalid JSON");
  } catch (const json::exception& e) {
    // e.g. out_of_range 406: a number that overflows a double ("1e400").
    throw ScenarioError(source, "", std::string("invalid JSON: ") + e.what());
  }
  return parse_root(j, source);
}

Scenario load_scenario_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path.string(), "/", "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_scenario_json(ss.str(), path.string());
}

}  // namespace bbx::sim
