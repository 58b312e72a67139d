#include <bbx/calib/calibration_file.hpp>
#include <bbx/calib/calibration_validity.hpp>

#include <cmath>
#include <sstream>

namespace bbx::calib {

namespace {

using ojson = nlohmann::ordered_json;

// Non-finite numbers are written as null (JSON has no NaN/inf).
ojson num(double v) { return std::isfinite(v) ? ojson(v) : ojson(nullptr); }

ojson vec(const Eigen::Vector3d& v) { return ojson::array({num(v[0]), num(v[1]), num(v[2])}); }

ojson mat(const Eigen::Matrix3d& m) {
  ojson a = ojson::array();
  for (int r = 0; r < 3; ++r) a.push_back(ojson::array({num(m(r, 0)), num(m(r, 1)), num(m(r, 2))}));
  return a;
}

ojson verdicts(const std::vector<AxisVerdict>& vs) {
  ojson a = ojson::array();
  for (const auto& v : vs) {
    a.push_back(ojson{{"axis", v.axis},
                      {"criterion", v.criterion},
                      {"measured", num(v.measured)},
                      {"unit", v.unit},
                      {"lower", num(v.lower)},
                      {"lower_inclusive", v.lower_inclusive},
                      {"upper", num(v.upper)},
                      {"upper_inclusive", v.upper_inclusive},
                      {"passed", v.passed},
                      {"detail", v.detail}});
  }
  return a;
}

// ---- reading ----

const nlohmann::json& at(const nlohmann::json& j, const std::string& key, const std::string& path) {
  if (!j.is_object() || !j.contains(key)) throw CalibrationFileError(path + "/" + key, "missing");
  return j.at(key);
}

double get_num(const nlohmann::json& j, const std::string& path) {
  if (!j.is_number()) throw CalibrationFileError(path, "expected a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw CalibrationFileError(path, "not finite");
  return v;
}

Eigen::Vector3d get_vec(const nlohmann::json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 3) throw CalibrationFileError(path, "expected an array of 3 numbers");
  Eigen::Vector3d v;
  for (std::size_t i = 0; i < 3; ++i) v[static_cast<Eigen::Index>(i)] = get_num(j[i], path + "/" + std::to_string(i));
  return v;
}

Eigen::Matrix3d get_mat(const nlohmann::json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 3) throw CalibrationFileError(path, "expected a 3x3 array (rows)");
  Eigen::Matrix3d m;
  for (std::size_t r = 0; r < 3; ++r) {
    m.row(static_cast<Eigen::Index>(r)) = get_vec(j[r], path + "/" + std::to_string(r)).transpose();
  }
  return m;
}

std::string get_str(const nlohmann::json& j, const std::string& path) {
  if (!j.is_string()) throw CalibrationFileError(path, "expected a string");
  return j.get<std::string>();
}

bool get_bool(const nlohmann::json& j, const std::string& path) {
  if (!j.is_boolean()) throw CalibrationFileError(path, "expected true or false");
  return j.get<bool>();
}

// An optional member: `fallback` when absent, else it must have the type (the error names it).
std::string optional_str(const nlohmann::json& obj, const char* key, const std::string& path) {
  return obj.contains(key) ? get_str(obj.at(key), path + "/" + key) : std::string();
}
bool optional_bool(const nlohmann::json& obj, const char* key, const std::string& path) {
  return obj.contains(key) && get_bool(obj.at(key), path + "/" + key);
}

FitReport get_report(const nlohmann::json& s, const std::string& path) {
  FitReport r;
  r.method = get_str(at(s, "method", path), path + "/method");
  r.model = get_str(at(s, "model", path), path + "/model");
  if (s.contains("quality")) {
    for (const auto& [k, v] : s.at("quality").items()) {
      if (v.is_number()) r.quality[k] = v.get<double>();
    }
  }
  if (s.contains("gates")) {
    const auto& gates = s.at("gates");
    if (!gates.is_array()) throw CalibrationFileError(path + "/gates", "expected an array");
    for (std::size_t i = 0; i < gates.size(); ++i) {
      const auto& g = gates[i];
      const std::string at_gate = path + "/gates/" + std::to_string(i);
      if (!g.is_object()) throw CalibrationFileError(at_gate, "expected an object");
      Gate x;
      x.name = optional_str(g, "name", at_gate);
      x.value = g.contains("value") && g.at("value").is_number() ? g.at("value").get<double>() : NAN;
      x.limit = g.contains("limit") && g.at("limit").is_number() ? g.at("limit").get<double>() : NAN;
      x.relation = optional_str(g, "relation", at_gate);
      x.unit = optional_str(g, "unit", at_gate);
      x.passed = optional_bool(g, "passed", at_gate);
      x.advice = optional_str(g, "advice", at_gate);
      r.gates.push_back(x);
    }
  }
  if (s.contains("notes")) {
    for (const auto& n : s.at("notes")) {
      if (n.is_string()) r.notes.push_back(n.get<std::string>());
    }
  }
  return r;
}

}  // namespace

ojson to_json(const FitReport& r) {
  ojson q = ojson::object();
  for (const auto& [k, v] : r.quality) q[k] = num(v);
  ojson gates = ojson::array();
  for (const auto& g : r.gates) {
    gates.push_back(ojson{{"name", g.name},
                          {"passed", g.passed},
                          {"value", num(g.value)},
                          {"relation", g.relation},
                          {"limit", num(g.limit)},
                          {"unit", g.unit},
                          {"advice", g.advice}});
  }
  return ojson{{"quality", q}, {"gates", gates}, {"notes", r.notes}};
}

ojson to_json(const ImuSelfTestResult& r) {
  ojson resp = ojson::array();
  ojson otp = ojson::array();
  for (std::size_t i = 0; i < 6; ++i) {
    resp.push_back(num(r.response_raw[i]));
    otp.push_back(num(r.otp_raw[i]));
  }
  return ojson{{"standard", "InvenSense AN-MPU-9250A-03, criteria A/B/C"},
               {"axes", ojson::array({"ax", "ay", "az", "gx", "gy", "gz"})},
               {"response_raw", resp},
               {"otp_raw", otp},
               {"verdicts", verdicts(r.verdicts)},
               {"passed", r.passed}};
}

ojson to_json(const MagSelfTestResult& r) {
  return ojson{{"standard", "AK8963 datasheet self-test limits (thesis Table 2.2)"},
               {"verdicts", verdicts(r.verdicts)},
               {"passed", r.passed},
               {"thesis_code_passed", r.thesis_code_passed},
               {"note", r.note}};
}

ojson to_json(const DriftResult& r) {
  return ojson{{"gyro_change_dps", vec(r.gyro_change_dps)},
               {"accel_change_mg", vec(r.accel_change_mg)},
               {"accel_norm_change_mg", num(r.accel_norm_change_mg)},
               {"pose_angle_deg", num(r.pose_angle_deg)},
               {"gyro_ok", r.gyro_ok},
               {"accel_ok", r.accel_ok},
               {"recalibration_needed", r.recalibration_needed},
               {"reasons", r.reasons}};
}

ojson to_json(const Calibration& c) {
  ojson j;
  j["format"] = "bbx-calibration";
  j["schema_version"] = c.schema_version;
  const Provenance& p = c.provenance;
  j["provenance"] = ojson{{"tool", p.tool},         {"tool_version", p.tool_version},
                          {"git_hash", p.git_hash}, {"created_utc", p.created_utc},
                          {"command", p.command},   {"input_path", p.input_path},
                          {"input_sha256", p.input_sha256}, {"forced", p.forced}};
  auto section = [](bool calibrated, const FitReport& r, const char* frame) {
    ojson s;
    s["calibrated"] = calibrated;
    s["frame"] = frame;
    s["method"] = r.method;
    s["model"] = r.model;
    return s;
  };
  ojson g = section(c.gyro.calibrated, c.gyro.report, "mpu");
  g["bias_rads"] = vec(c.gyro.bias_rads);
  g.update(to_json(c.gyro.report));
  j["gyro"] = g;
  ojson a = section(c.accel.calibrated, c.accel.report, "mpu");
  a["offset_mps2"] = vec(c.accel.offset_mps2);
  a["matrix"] = mat(c.accel.matrix);
  a.update(to_json(c.accel.report));
  j["accel"] = a;
  ojson m = section(c.mag.calibrated, c.mag.report, "mag");
  m["hard_iron_uT"] = vec(c.mag.hard_iron_uT);
  m["soft_iron"] = mat(c.mag.soft_iron);
  m["field_uT"] = c.mag.field_uT ? num(*c.mag.field_uT) : ojson(nullptr);
  m.update(to_json(c.mag.report));
  j["mag"] = m;
  if (c.imu_self_test || c.mag_self_test) {
    ojson st = ojson::object();
    if (c.imu_self_test) st["imu"] = to_json(*c.imu_self_test);
    if (c.mag_self_test) st["mag"] = to_json(*c.mag_self_test);
    j["self_test"] = st;
  }
  if (c.drift) j["drift"] = to_json(*c.drift);
  return j;
}

std::string write_calibration(const Calibration& c) { return to_json(c).dump(2) + "\n"; }

Calibration read_calibration_text(const std::string& text) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range 406: a number that overflows a double ("1e400").
    throw CalibrationFileError("", std::string("not valid JSON: ") + e.what());
  }
  if (get_str(at(j, "format", ""), "/format") != "bbx-calibration") {
    throw CalibrationFileError("/format", "not a bbx calibration file");
  }
  Calibration c;
  const auto& ver = at(j, "schema_version", "");
  if (!ver.is_number_integer()) throw CalibrationFileError("/schema_version", "expected an integer");
  c.schema_version = ver.get<int>();
  if (c.schema_version < 1 || c.schema_version > calibration_schema_version) {
    throw CalibrationFileError("/schema_version",
                               "unsupported version " + std::to_string(c.schema_version) +
                                   " (this build reads 1.." +
                                   std::to_string(calibration_schema_version) + ")");
  }
  if (j.contains("provenance")) {
    const auto& p = j.at("provenance");
    if (!p.is_object()) throw CalibrationFileError("/provenance", "expected an object");
    c.provenance.tool = optional_str(p, "tool", "/provenance");
    c.provenance.tool_version = optional_str(p, "tool_version", "/provenance");
    c.provenance.git_hash = optional_str(p, "git_hash", "/provenance");
    c.provenance.created_utc = optional_str(p, "created_utc", "/provenance");
    c.provenance.command = optional_str(p, "command", "/provenance");
    c.provenance.input_path = optional_str(p, "input_path", "/provenance");
    c.provenance.input_sha256 = optional_str(p, "input_sha256", "/provenance");
    c.provenance.forced = optional_bool(p, "forced", "/provenance");
  }
  const auto& g = at(j, "gyro", "");
  c.gyro.calibrated = get_bool(at(g, "calibrated", "/gyro"), "/gyro/calibrated");
  c.gyro.bias_rads = get_vec(at(g, "bias_rads", "/gyro"), "/gyro/bias_rads");
  c.gyro.report = get_report(g, "/gyro");
  const auto& a = at(j, "accel", "");
  c.accel.calibrated = get_bool(at(a, "calibrated", "/accel"), "/accel/calibrated");
  c.accel.offset_mps2 = get_vec(at(a, "offset_mps2", "/accel"), "/accel/offset_mps2");
  c.accel.matrix = get_mat(at(a, "matrix", "/accel"), "/accel/matrix");
  c.accel.report = get_report(a, "/accel");
  const auto& m = at(j, "mag", "");
  c.mag.calibrated = get_bool(at(m, "calibrated", "/mag"), "/mag/calibrated");
  c.mag.hard_iron_uT = get_vec(at(m, "hard_iron_uT", "/mag"), "/mag/hard_iron_uT");
  c.mag.soft_iron = get_mat(at(m, "soft_iron", "/mag"), "/mag/soft_iron");
  const auto& f = at(m, "field_uT", "/mag");
  if (!f.is_null()) c.mag.field_uT = get_num(f, "/mag/field_uT");
  c.mag.report = get_report(m, "/mag");
  const auto problems = validity_problems(c);
  if (!problems.empty()) throw CalibrationFileError(problems.front().field, problems.front().message);
  return c;
}

Calibration read_calibration(std::istream& in) {
  std::ostringstream ss;
  ss << in.rdbuf();
  return read_calibration_text(ss.str());
}

}  // namespace bbx::calib
