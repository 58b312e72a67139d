// bbx-sim: run a scenario and write truth, register samples and GPS NMEA (docs/scenarios.md).
#include <cstdint>
#include <exception>
#include <fstream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <bbx/sim/csv.hpp>
#include <bbx/sim/dump.hpp>
#include <bbx/sim/scenario_json.hpp>
#include <bbx/sim/offline_run.hpp>

namespace {

bool write_file(const std::string& path, const auto& writer) {
  std::ofstream out(path, std::ios::binary);
  if (!out) {
    fmt::print(stderr, "bbx-sim: cannot write {}\n", path);
    return false;
  }
  writer(out);
  out.flush();
  if (!out) {
    fmt::print(stderr, "bbx-sim: error writing {}\n", path);
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bbx-sim: simulate a scenario (MPU-9250 + AK8963 + GPS) with ground truth"};
  std::string scenario_path;
  std::optional<std::uint64_t> seed;
  std::string truth_path;
  std::string samples_path;
  std::string nmea_path;
  std::string json_path;
  std::string truth_internal_path;
  std::string dump_path;
  app.add_option("scenario", scenario_path, "scenario JSON file (docs/scenarios.md)")->required();
  app.add_option("--seed", seed, "noise seed (default: the scenario's seed)");
  app.add_option("--truth", truth_path, "truth CSV at every data-ready tick")->required();
  app.add_option("--samples", samples_path, "register samples CSV")->required();
  app.add_option("--nmea", nmea_path, "GPS NMEA byte stream (UART3)");
  app.add_option("--sim-json", json_path, "run description: seed, crash truth, full scenario");
  app.add_option("--dump", dump_path, "serial dump (docs/dump-format.md, section m) of the run");
  app.add_option("--truth-internal", truth_internal_path,
                 "truth CSV at the 1 kHz internal rate (same columns as --truth)");
  CLI11_PARSE(app, argc, argv);

  bbx::sim::Scenario scenario;
  try {
    scenario = bbx::sim::load_scenario_file(scenario_path);
  } catch (const bbx::sim::ScenarioError& e) {
    fmt::print(stderr, "bbx-sim: {}\n", e.what());
    return 2;
  }
  const std::uint64_t run_seed = seed.value_or(scenario.seed);
  bbx::sim::SimResult result;
  try {
    result = bbx::sim::simulate(scenario, run_seed);
  } catch (const std::exception& e) {
    fmt::print(stderr, "bbx-sim: {}\n", e.what());
    return 2;
  }
  bool ok = write_file(truth_path, [&](std::ostream& o) { bbx::sim::write_truth_csv(o, result); });
  ok = ok && write_file(samples_path, [&](std::ostream& o) { bbx::sim::write_samples_csv(o, result); });
  if (!nmea_path.empty()) {
    ok = ok && write_file(nmea_path, [&](std::ostream& o) { bbx::sim::write_nmea(o, result); });
  }
  if (!json_path.empty()) {
    ok = ok && write_file(json_path, [&](std::ostream& o) {
      bbx::sim::write_sim_json(o, result, scenario, run_seed);
    });
  }
  if (!truth_internal_path.empty()) {
    ok = ok && write_file(truth_internal_path, [&](std::ostream& o) {
      bbx::sim::write_truth_csv(o, bbx::sim::truth_at_rate(scenario, 1000.0));
    });
  }
  if (!dump_path.empty()) {
    ok = ok && write_file(dump_path, [&](std::ostream& o) { o << bbx::sim::write_dump(result); });
  }
  if (!ok) return 1;
  fmt::print("bbx-sim: {} samples, {:.2f} s, {} crash(es), {} NMEA sentences, seed {}\n",
             result.samples.size(), result.truth.empty() ? 0.0 : result.truth.back().t_s,
             result.crashes.size(), result.nmea.size(), run_seed);
  return 0;
}
