#include "machine_outputs.hpp"

#include <sstream>

#include <nlohmann/json.hpp>

#include <bbx/calib/calibration_file.hpp>
#include <bbx/event/report.hpp>
#include <bbx/fusion/orientation_csv.hpp>
#include <bbx/nav/nav_output.hpp>
#include <bbx/parse/export.hpp>
#include <bbx/version.hpp>

namespace bbx::report {
namespace {

const std::vector<std::string> parse_names{"imu.csv", "gps.csv", "poweron.json", "factory.json", "health.json",
                                           "events.json", "parse-report.json"};
const std::vector<std::string> event_names{"event.json", "delta_v.csv", "precrash.csv", "acceleration_563.csv",
                                           "rollover.csv"};

template <class F>
std::string streamed(F&& write) {
  std::ostringstream out;
  write(out);
  return out.str();
}

/// bbx-nav's sidecar (docs/bbx-nav.md "Sidecar JSON") for the report's run.
std::string nav_sidecar(const Evidence& e) {
  nlohmann::json meta{{"tool", "bbx-report"}, {"bbx_version", version_string}, {"git_hash", git_hash},
                      {"input", {{"path", e.in.dump->name}, {"sha256", e.in.dump->sha256},
                                 {"parse_errors", e.dump.error_count()}, {"damage", e.damage}}}};
  meta["calibration"] = e.in.calib ? nlohmann::json{{"path", e.in.calib->name}, {"sha256", e.in.calib->sha256}}
                                   : nlohmann::json(e.calib_source);
  const auto& m = e.mounting.body_from_mpu;
  meta["mounting"] = {{"method", vehicle::to_string(e.mounting.method)}, {"uncertainty_deg", e.mounting.uncertainty_deg},
                      {"body_from_mpu", {{m(0, 0), m(0, 1), m(0, 2)}, {m(1, 0), m(1, 1), m(1, 2)}, {m(2, 0), m(2, 1), m(2, 2)}}},
                      {"problems", e.mounting.problems}};
  meta["parameters"] = nav::params_json(e.nav_params);
  meta["result"] = nav::summary_json(*e.nav, m);
  return meta.dump(2) + "\n";
}

}  // namespace

std::vector<std::string> machine_output_names(const ReportInputs& in) {
  std::vector<std::string> names = parse_names;
  if (in.factory && !in.calib) names.emplace_back("calib.json");
  names.insert(names.end(), event_names.begin(), event_names.end());
  for (const char* n : {"nav.csv", "nav.json", "orientation_bbx.csv", "orientation_madgwick.csv"}) names.emplace_back(n);
  return names;
}

std::vector<std::pair<std::string, std::string>> machine_outputs(const Evidence& e) {
  std::vector<std::pair<std::string, std::string>> f;
  const auto& d = e.dump;
  f.emplace_back("imu.csv", streamed([&](std::ostream& o) { parse::write_imu_csv(o, d); }));
  f.emplace_back("gps.csv", streamed([&](std::ostream& o) { parse::write_gps_csv(o, d); }));
  f.emplace_back("poweron.json", parse::poweron_json(d));
  f.emplace_back("factory.json", parse::factory_json(d));
  f.emplace_back("health.json", parse::health_json(d));
  f.emplace_back("events.json", parse::events_json(d));
  f.emplace_back("parse-report.json", parse::report_json(d, {}));
  if (e.in.factory && !e.in.calib) f.emplace_back("calib.json", calib::write_calibration(e.calib));
  f.emplace_back("event.json", event::event_json(e.analysis));
  f.emplace_back("delta_v.csv", event::delta_v_csv(e.analysis));
  f.emplace_back("precrash.csv", event::precrash_csv(e.analysis));
  f.emplace_back("acceleration_563.csv", event::acceleration_csv(e.analysis));
  f.emplace_back("rollover.csv", event::rollover_csv(e.analysis));
  // A failed step still gets its file, saying why, so the set of names is fixed.
  f.emplace_back("nav.csv", e.nav ? streamed([&](std::ostream& o) { nav::write_nav_csv(o, *e.nav); })
                                  : "# no navigation: " + e.nav_problem + "\n");
  f.emplace_back("nav.json", e.nav ? nav_sidecar(e) : nlohmann::json{{"error", e.nav_problem}}.dump(2) + "\n");
  for (const auto& [name, run] : {std::pair{"orientation_bbx.csv", &e.default_filter},
                                  std::pair{"orientation_madgwick.csv", &e.seed_filter}})
    f.emplace_back(name, run->result ? streamed([&](std::ostream& o) { fusion::write_orientation_csv(o, *run->result); })
                                     : "# " + run->name + " failed: " + run->problem + "\n");
  return f;
}

}  // namespace bbx::report
