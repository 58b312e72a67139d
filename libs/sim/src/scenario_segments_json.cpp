// Scenario JSON: the motion segment objects (pose, rotation, random_rotation, tumble, drive,
// crash), docs/scenarios.md "Segments".
#include <string>

#include "json_reader.hpp"

namespace bbx::sim::detail {

namespace {

Face parse_face(const std::string& s, const Reader& r, const std::string& path) {
  if (s == "x_up") return Face::x_up;
  if (s == "x_down") return Face::x_down;
  if (s == "y_up") return Face::y_up;
  if (s == "y_down") return Face::y_down;
  if (s == "z_up") return Face::z_up;
  if (s == "z_down") return Face::z_down;
  r.fail(path, "must be one of x_up x_down y_up y_down z_up z_down");
}

}  // namespace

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

}  // namespace bbx::sim::detail
