// Section 3: system status. Self-test verdicts with their criteria, calibration source and gate
// results, factory-vs-power-on drift, the device's health counters and the parser's accounting
// of every line ("nothing lost").
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "html.hpp"
#include "sections.hpp"

namespace bbx::report {
namespace {

std::string limits(const calib::AxisVerdict& v) {
  const auto side = [](double x) { return std::isfinite(x) ? fmt::format("{:g}", x) : std::string("&infin;"); };
  return fmt::format("{}{}, {}{}", v.lower_inclusive ? "[" : "(", std::isfinite(v.lower) ? side(v.lower) : "-&infin;",
                     side(v.upper), v.upper_inclusive ? "]" : ")");
}

std::string self_test_table(const calib::Calibration& c) {
  Table t{"selftest-table", "Self-test verdicts (factory record)", "calibration", {},
          {"sensor", "axis", "criterion", "measured", "unit", "accepted range", "detail", "verdict"},
          {"sensor", "axis", "criterion", "measured", "unit", "limits", "detail", "passed"}, {}};
  const auto add = [&](const std::string& sensor, const std::vector<calib::AxisVerdict>& verdicts) {
    for (const auto& v : verdicts)
      t.rows.push_back({{sensor, ""}, {esc(v.axis), ""}, {esc(v.criterion), ""}, {num(v.measured, 2), ""},
                        {esc(v.unit), ""}, {limits(v), ""}, {esc(v.detail), ""}, {verdict(v.passed), ""}});
  };
  if (c.imu_self_test) add("MPU-9250", c.imu_self_test->verdicts);
  if (c.mag_self_test) add("AK8963", c.mag_self_test->verdicts);
  if (t.rows.empty()) return "<p class=\"flag\">No self-test record: give the factory dump (--factory) or a "
                             "calibration file that carries the self-tests.</p>\n";
  std::string out = t.render();
  if (c.mag_self_test && !c.mag_self_test->note.empty()) out += "<p>" + esc(c.mag_self_test->note) + "</p>\n";
  return out;
}

std::string gates_table(const calib::Calibration& c) {
  Table t{"gates-table", "Calibration quality gates", "calibration", {},
          {"sensor", "method", "gate", "value", "limit", "unit", "verdict"},
          {"sensor", "method", "name", "value", "limit", "unit", "passed"}, {}};
  const auto add = [&](const char* sensor, bool calibrated, const calib::FitReport& r) {
    if (!calibrated) {
      t.rows.push_back({{sensor, ""}, {"not calibrated", "flag"}, {"", ""}, {"", ""}, {"", ""}, {"", ""}, {"", ""}});
      return;
    }
    if (r.gates.empty())
      t.rows.push_back({{sensor, ""}, {esc(r.method), ""}, {"no gate evaluated", "flag"}, {"", ""}, {"", ""}, {"", ""}, {"", ""}});
    for (const auto& g : r.gates)
      t.rows.push_back({{sensor, ""}, {esc(r.method), ""}, {esc(g.name), ""}, {num(g.value, 3), ""},
                        {esc(g.relation) + " " + num(g.limit, 3), ""}, {esc(g.unit), ""}, {verdict(g.passed), ""}});
  };
  add("gyroscope", c.gyro.calibrated, c.gyro.report);
  add("accelerometer", c.accel.calibrated, c.accel.report);
  add("magnetometer", c.mag.calibrated, c.mag.report);
  return t.render();
}

std::string drift_table(const Evidence& e) {
  if (!e.drift) return "<p class=\"flag\">Drift not checked: " + esc(e.drift_note) + ".</p>\n";
  const auto& d = *e.drift;
  std::vector<KeyValue> rows{
      {"gyro bias change x, y, z (deg/s)", "gyro_change_dps",
       fmt::format("{}, {}, {}", num(d.gyro_change_dps.x(), 3), num(d.gyro_change_dps.y(), 3), num(d.gyro_change_dps.z(), 3))},
      {"gyro verdict", "gyro_ok", verdict(d.gyro_ok)},
      {"|a| change (mg)", "accel_norm_change_mg", num(d.accel_norm_change_mg, 1)},
      {"accelerometer verdict", "accel_ok", verdict(d.accel_ok)},
      {"pose change between the captures (deg)", "pose_angle_deg", num(d.pose_angle_deg, 1)},
      {"recalibration needed", "recalibration_needed", d.recalibration_needed ? "<span class=\"fail\">yes</span>" : "no"}};
  std::string out = key_value_table("drift-table", "drift", rows);
  out += bullet_list(d.reasons);
  return out;
}

std::string record_table(const std::string& id, const parse::NamedRecord& r) {
  if (!r.present) return "<p class=\"flag\">not in this dump</p>\n";
  Table t{id, "", "dump", {}, {"field", "value", "unit", "meaning"}, {"field", "value", "unit", "meaning"}, {}};
  for (std::size_t i = 0; i < r.spec.size() && i < r.values.size(); ++i) {
    const auto& v = r.values[i];
    t.rows.push_back({{esc(r.spec[i].name), ""},
                      v ? Cell{esc(v->text), ""} : Cell{"missing", "flag"},
                      {esc(r.spec[i].unit), ""}, {esc(r.spec[i].meaning), ""}});
  }
  return t.render();
}

std::string accounting(const parse::ParseResult& d) {
  const auto& c = d.counts;
  Table t{"parse-table", "Line accounting (docs/dump-format.md section 8)", "parse-report.json", {},
          {"section", "lines", "accepted", "rejected", "declared"}, {"section", "lines", "accepted", "rejected", "declared"}, {}};
  std::size_t sum = c.structural + c.console + c.unknown;
  for (const auto& [name, s] : {std::pair{"f (factory)", &c.f}, {"l (power-on)", &c.l}, {"m (IMU)", &c.m},
                                {"g (GPS)", &c.g}, {"h (health)", &c.h}, {"e (events)", &c.e}}) {
    sum += s->lines + s->blank;
    if (!s->present) continue;
    t.rows.push_back({{name, ""}, {std::to_string(s->lines), ""}, {std::to_string(s->accepted), ""},
                      {std::to_string(s->rejected), s->rejected ? "fail" : ""},
                      {s->declared ? std::to_string(*s->declared) : "not declared", ""}});
  }
  std::string out = t.render();
  out += fmt::format(
      "<p>{} lines read: {} structural, {} console, {} unknown, the rest in sections (above). Sum of the "
      "buckets: {} ({}). Errors: {}, warnings: {}. IMU samples: {} accepted of {} expected ({} missing); GPS "
      "records: {} ({} missing). Ring unrolled: {}.</p>\n",
      c.total_lines, c.structural, c.console, c.unknown, sum,
      sum == c.total_lines ? "every line accounted for" : "<span class=\"fail\">MISMATCH</span>", d.error_count(),
      d.warning_count(), d.imu.samples.size(), d.imu.expected_samples, d.imu.missing_samples, d.gps.records.size(),
      d.gps.missing_records, d.imu.chronological ? "yes" : "<span class=\"fail\">no (address order)</span>");
  return out;
}

/// The parser's diagnostics by kind: count, first line, first message (bbx-parse lists them all).
std::string diagnostics_table(const parse::ParseResult& d) {
  struct Kind {
    std::size_t count = 0;
    const parse::Diagnostic* first = nullptr;
  };
  std::map<std::pair<int, std::string_view>, Kind> kinds;  // severity (errors first), kind name
  for (const auto& diag : d.diagnostics) {
    Kind& k = kinds[{diag.severity == parse::Severity::error ? 0 : 1, parse::to_string(diag.kind)}];
    if (!k.first) k.first = &diag;
    ++k.count;
  }
  if (kinds.empty()) return "<p>No parse diagnostic: every line was accepted.</p>\n";
  Table t{"diagnostics-table", "Parse diagnostics by kind (parse-report.json lists each)", "parse-report.json", {},
          {"severity", "kind", "count", "first line", "first message"}, {"severity", "kind", "count", "line", "message"}, {}};
  for (const auto& [key, k] : kinds)
    t.rows.push_back({{std::string(parse::to_string(k.first->severity)), key.first == 0 ? "fail" : ""},
                      {esc(key.second), ""}, {std::to_string(k.count), ""},
                      {k.first->line ? std::to_string(k.first->line) : "whole input", ""}, {esc(k.first->message), ""}});
  return t.render();
}

std::string poweron_flags(const parse::NamedRecord& l) {
  const auto yn = [&](const char* name) {
    const auto v = l.yes_no(name);
    return v ? std::string(*v ? "yes" : "no") : std::string("<span class=\"flag\">not recorded</span>");
  };
  return key_value_table("poweron-flags", "dump",
                         {{"power-on calibration done", "power_on_calibrated", yn("power_on_calibrated")},
                          {"IMU self-test passed (device's own flag)", "imu_self_test_passed", yn("imu_self_test_passed")},
                          {"magnetometer self-test passed (device's own flag)", "mag_self_test_passed", yn("mag_self_test_passed")},
                          {"factory calibration present in the device", "factory_calibration_present", yn("factory_calibration_present")}});
}

}  // namespace

std::string section_status(const Evidence& e) {
  std::string out = "<section id=\"status\"><h2>3. System status</h2>\n";
  out += "<h3>Device flags at power-on</h3>\n" + poweron_flags(e.dump.poweron);
  out += "<h3>Self-tests</h3>\n" + self_test_table(e.calib);
  out += "<h3>Calibration</h3>\n<p>Source: " + esc(e.calib_source) + ".</p>\n" + gates_table(e.calib);
  out += "<h3>Factory versus power-on drift</h3>\n" + drift_table(e);
  out += "<h3>Health counters</h3>\n" + record_table("health-table", e.dump.health);
  out += "<h3>Parse diagnostics</h3>\n" + accounting(e.dump) + diagnostics_table(e.dump);
  return out + "</section>\n";
}

}  // namespace bbx::report
