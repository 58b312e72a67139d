#include <bbx/sim/scenario_json.hpp>

#include <fstream>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace bbx::sim {

namespace {

using nlohmann::json;

/// Strict reader of one JSON object: typed getters, JSON-pointer paths, unknown keys rejected.
class Reader {
 public:
  Reader(const json& j, std::string path, const std::string& source)
      : j_(j), path_(std::move(path)), source_(source) {
    if (!j_.is_object()) fail(path_, "must be an object");
  }
  [[noreturn]] void fail(const std::string& path, const std::string& why) const {
    throw ScenarioError(source_, path.empty() ? "/" : path, why);
  }
  [[nodiscard]] std::string at(const char* key) const { return path_ + "/" + key; }
  [[nodiscard]] const json* find(const char* key) {
    used_.insert(key);
    const auto it = j_.find(key);
    return it == j_.end() ? nullptr : &*it;
  }
  void number(const char* key, double& out) {
    if (const json* v = find(key)) {
      if (!v->is_number()) fail(at(key), "must be a number");
      out = v->get<double>();
      if (!std::isfinite(out)) fail(at(key), "number out of range");
    }
  }
  void optional_number(const char* key, std::optional<double>& out) {
    if (const json* v = find(key)) {
      if (v->is_null()) {
        out.reset();
        return;
      }
      if (!v->is_number()) fail(at(key), "must be a number or null");
      out = v->get<double>();
      if (!std::isfinite(*out)) fail(at(key), "number out of range");
    }
  }
  void integer(const char* key, int& out) {
    if (const json* v = find(key)) {
      if (!v->is_number_integer()) fail(at(key), "must be an integer");
      const bool fits = v->is_number_unsigned()
                            ? v->get<std::uint64_t>() <= static_cast<std::uint64_t>(std::numeric_limits<int>::max())
                            : v->get<std::int64_t>() >= std::numeric_limits<int>::min() &&
                                  v->get<std::int64_t>() <= std::numeric_limits<int>::max();
      if (!fits) fail(at(key), "integer out of range");
      out = v->get<int>();
    }
  }
  void unsigned64(const char* key, std::uint64_t& out) {
    if (const json* v = find(key)) {
      if (!v->is_number_unsigned() && !(v->is_number_integer() && v->get<std::int64_t>() >= 0)) {
        fail(at(key), "must be a non-negative integer");
      }
      out = v->get<std::uint64_t>();
    }
  }
  void boolean(const char* key, bool& out) {
    if (const json* v = find(key)) {
      if (!v->is_boolean()) fail(at(key), "must be true or false");
      out = v->get<bool>();
    }
  }
  void string(const char* key, std::string& out) {
    if (const json* v = find(key)) {
      if (!v->is_string()) fail(at(key), "must be a string");
      out = v->get<std::string>();
    }
  }
  void vector3(const char* key, Eigen::Vector3d& out) {
    if (const json* v = find(key)) out = to_vector3(*v, at(key));
  }
  [[nodiscard]] Eigen::Vector3d to_vector3(const json& v, const std::string& path) const {
    if (!v.is_array() || v.size() != 3) fail(path, "must be an array of 3 numbers");
    Eigen::Vector3d r;
    for (std::size_t i = 0; i < 3; ++i) {
      if (!v[i].is_number()) fail(path, "must be an array of 3 numbers");
      r(static_cast<Eigen::Index>(i)) = v[i].get<double>();
    }
    return r;
  }
  void matrix3(const char* key, Eigen::Matrix3d& out) {
    if (const json* v = find(key)) {
      if (!v->is_array() || v->size() != 3) fail(at(key), "must be 3 rows of 3 numbers");
      for (std::size_t i = 0; i < 3; ++i) {
        out.row(static_cast<Eigen::Index>(i)) =
            to_vector3((*v)[i], at(key) + "/" + std::to_string(i)).transpose();
      }
    }
  }
  void bytes3(const char* key, std::array<std::uint8_t, 3>& out) {
    if (const json* v = find(key)) {
      if (!v->is_array() || v->size() != 3) fail(at(key), "must be an array of 3 integers 0..255");
      for (std::size_t i = 0; i < 3; ++i) {
        if (!(*v)[i].is_number_integer() || (*v)[i].get<int>() < 0 || (*v)[i].get<int>() > 255) {
          fail(at(key), "must be an array of 3 integers 0..255");
        }
        out[i] = static_cast<std::uint8_t>((*v)[i].get<int>());
      }
    }
  }
  /// Call after reading: rejects keys nobody asked for (typos must not be silently ignored).
  void done() const {
    for (const auto& [k, v] : j_.items()) {
      if (used_.count(k) == 0) fail(path_ + "/" + k, "unknown key");
    }
  }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const std::string& source() const { return source_; }

 private:
  const json& j_;
  std::string path_;
  const std::string& source_;
  std::set<std::string> used_;
};

Face parse_face(const std::string& s, const Reader& r, const std::string& path) {
  if (s == "x_up") return Face::x_up;
  if (s == "x_down") return Face::x_down;
  if (s == "y_up") return Face::y_up;
  if (s == "y_down") return Face::y_down;
  if (s == "z_up") return Face::z_up;
  if (s == "z_down") return Face::z_down;
  r.fail(path, "must be one of x_up x_down y_up y_down z_up z_down");
}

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

Segment parse_segment(const json& j, const std::string& path, const std::string& source) {
  Reader r(j, path, source);
  std::string type;
  r.string("type", type);
  if (type == "pose") {
    PoseSegment s;
    r.number("duration_s", s.duration_s);
    r.number("transition_s", s.transition_s);
    r.number("heading_deg", s.heading_deg);
    r.number("pitch_deg", s.pitch_deg);
    r.number("roll_deg", s.roll_deg);
    std::string face;
    r.string("face", face);
    if (!face.empty()) s.face = parse_face(face, r, r.at("face"));
    r.boolean("hold", s.hold);
    r.done();
    return s;
  }
  if (type == "rotation") {
    RotationSegment s;
    r.number("duration_s", s.duration_s);
    if (const json* a = r.find("axis_body")) {
      if (a->is_string()) {
        const std::string n = a->get<std::string>();
        const double sign = (!n.empty() && n[0] == '-') ? -1.0 : 1.0;
        const std::string axis = (!n.empty() && (n[0] == '-' || n[0] == '+')) ? n.substr(1) : n;
        if (axis == "x") s.axis_body = sign * Eigen::Vector3d::UnitX();
        else if (axis == "y") s.axis_body = sign * Eigen::Vector3d::UnitY();
        else if (axis == "z") s.axis_body = sign * Eigen::Vector3d::UnitZ();
        else r.fail(r.at("axis_body"), "must be x, y, z (optionally signed) or [x, y, z]");
      } else {
        s.axis_body = r.to_vector3(*a, r.at("axis_body"));
      }
    }
    r.number("rate_dps", s.rate_dps);
    r.number("ramp_s", s.ramp_s);
    r.done();
    return s;
  }
  if (type == "random_rotation") {
    RandomRotationSegment s;
    r.number("duration_s", s.duration_s);
    r.number("rms_rate_dps", s.rms_rate_dps);
    r.number("max_frequency_hz", s.max_frequency_hz);
    r.integer("components", s.components);
    r.unsigned64("seed", s.seed);
    r.number("ramp_s", s.ramp_s);
    r.done();
    return s;
  }
  if (type == "tumble") {
    TumbleSegment s;
    r.number("duration_s", s.duration_s);
    r.number("spin_rate_dps", s.spin_rate_dps);
    r.number("tilt_max_deg", s.tilt_max_deg);
    r.number("tilt_cycles", s.tilt_cycles);
    r.number("ramp_s", s.ramp_s);
    r.done();
    return s;
  }
  if (type == "drive") {
    DriveSegment s;
    r.number("duration_s", s.duration_s);
    r.number("speed_end_kmh", s.speed_end_kmh);
    r.number("turn_deg", s.turn_deg);
    r.number("slope_deg", s.slope_deg);
    r.done();
    return s;
  }
  if (type == "crash") {
    CrashSegment s;
    std::string shape = "haversine";
    r.string("shape", shape);
    if (shape == "haversine") s.shape = PulseShape::haversine;
    else if (shape == "half_sine") s.shape = PulseShape::half_sine;
    else if (shape == "recorded") s.shape = PulseShape::recorded;
    else r.fail(r.at("shape"), "must be haversine, half_sine or recorded");
    r.number("duration_s", s.duration_s);
    r.optional_number("delta_v_kmh", s.delta_v_kmh);
    r.optional_number("peak_g", s.peak_g);
    std::string direction;
    r.string("direction", direction);
    if (!direction.empty()) {
      if (direction == "frontal") s.pdof_deg = 0.0;
      else if (direction == "rear") s.pdof_deg = 180.0;
      else if (direction == "side_right") s.pdof_deg = 90.0;
      else if (direction == "side_left") s.pdof_deg = -90.0;
      else if (direction != "oblique") r.fail(r.at("direction"), "must be frontal, rear, side_left, side_right or oblique");
    }
    r.number("pdof_deg", s.pdof_deg);
    if (const json* rec = r.find("recorded")) {
      if (!rec->is_array()) r.fail(r.at("recorded"), "must be an array of [t_s, accel] pairs");
      for (std::size_t i = 0; i < rec->size(); ++i) {
        const json& pt = (*rec)[i];
        if (!pt.is_array() || pt.size() != 2 || !pt[0].is_number() || !pt[1].is_number()) {
          r.fail(r.at("recorded") + "/" + std::to_string(i), "must be [t_s, accel]");
        }
        s.recorded.push_back({pt[0].get<double>(), pt[1].get<double>()});
      }
    }
    r.number("yaw_change_deg", s.yaw_change_deg);
    r.number("roll_deg", s.roll_deg);
    r.number("rotation_s", s.rotation_s);
    r.number("stop_s", s.stop_s);
    r.done();
    return s;
  }
  r.fail(r.at("type"), "must be pose, rotation, random_rotation, tumble, drive or crash");
}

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

json vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }
json mat(const Eigen::Matrix3d& m) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < 3; ++i) rows.push_back(vec(m.row(i).transpose()));
  return rows;
}
json bytes(const std::array<std::uint8_t, 3>& b) { return json::array({b[0], b[1], b[2]}); }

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
              {"speed_sigma_mps", g.speed_sigma_mps}, {"satellites", g.satellites},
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
