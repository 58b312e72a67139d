// bbx-sim: run a scenario and write truth, register samples and GPS NMEA (docs/scenarios.md).
// Thin front end: scenario read through bbx::io, size checked before the run, every output
// claimed before anything is written. Exit codes: docs/exit-codes.md (and --help).
#include <cstdint>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <bbx/io/input.hpp>
#include <bbx/io/output.hpp>
#include <bbx/sim/csv.hpp>
#include <bbx/sim/dump.hpp>
#include <bbx/sim/run_size.hpp>
#include <bbx/sim/scenario_json.hpp>
#include <bbx/sim/offline_run.hpp>

#include "cli.hpp"

int main(int argc, char** argv) {
  using bbx::io::ExitCode;
  CLI::App app{"bbx-sim: simulate a scenario (MPU-9250 + AK8963 + GPS) with ground truth"};
  bbx::app::setup(app, "bbx-sim");
  std::string scenario_path;
  std::optional<std::uint64_t> seed;
  std::string truth_path, samples_path, nmea_path, json_path, truth_internal_path, dump_path;
  bbx::sim::RunSizeParams size;
  app.add_option("scenario", scenario_path, "scenario JSON file (docs/scenarios.md), - for stdin")->required();
  app.add_option("--seed", seed, "noise seed (default: the scenario's seed)");
  app.add_option("--truth", truth_path, "truth CSV at every data-ready tick")->required();
  app.add_option("--samples", samples_path, "register samples CSV")->required();
  app.add_option("--nmea", nmea_path, "GPS NMEA byte stream (UART3)");
  app.add_option("--sim-json", json_path, "run description: seed, crash truth, full scenario");
  app.add_option("--dump", dump_path, "serial dump (docs/dump-format.md, section m) of the run");
  app.add_option("--truth-internal", truth_internal_path,
                 "truth CSV at the 1 kHz internal rate (same columns as --truth)");
  app.add_option("--max-bytes", size.max_bytes, "refuse runs whose results need more memory [bytes]")
      ->capture_default_str();
  return bbx::app::run(app, argc, argv, [&] {
    bbx::io::Outputs outs;
    const bbx::io::Input in = bbx::io::read_input(scenario_path);
    outs.protect(in);
    using Writer = std::function<void(std::ostream&)>;
    std::vector<std::pair<std::string, Writer>> files;
    bbx::sim::Scenario scenario;
    bbx::sim::SimResult result;
    std::uint64_t run_seed = 0;
    files.emplace_back(truth_path, [&](std::ostream& o) { bbx::sim::write_truth_csv(o, result); });
    files.emplace_back(samples_path, [&](std::ostream& o) { bbx::sim::write_samples_csv(o, result); });
    if (!nmea_path.empty()) files.emplace_back(nmea_path, [&](std::ostream& o) { bbx::sim::write_nmea(o, result); });
    if (!json_path.empty())
      files.emplace_back(json_path, [&](std::ostream& o) { bbx::sim::write_sim_json(o, result, scenario, run_seed); });
    if (!truth_internal_path.empty())
      files.emplace_back(truth_internal_path, [&](std::ostream& o) {
        bbx::sim::write_truth_csv(o, bbx::sim::truth_at_rate(scenario, 1000.0));
      });
    if (!dump_path.empty()) files.emplace_back(dump_path, [&](std::ostream& o) { o << bbx::sim::write_dump(result); });
    for (const auto& f : files) outs.claim(f.first);
    try {
      scenario = bbx::sim::parse_scenario_json(in.bytes, scenario_path);
    } catch (const bbx::sim::ScenarioError& e) {
      throw bbx::io::Failure(ExitCode::invalid, e.what());
    }
    size.internal_truth = !truth_internal_path.empty();
    if (const std::string why = bbx::sim::run_size_problem(scenario, size); !why.empty())
      throw bbx::io::Failure(ExitCode::invalid, scenario_path + ": " + why);
    run_seed = seed.value_or(scenario.seed);
    try {
      result = bbx::sim::simulate(scenario, run_seed);
    } catch (const std::invalid_argument& e) {
      throw bbx::io::Failure(ExitCode::invalid, scenario_path + ": " + e.what());
    }
    std::vector<std::unique_ptr<bbx::io::OutputFile>> open;
    for (const auto& [path, writer] : files) {
      open.push_back(outs.open(path));
      writer(open.back()->stream());
    }
    bbx::io::commit_all(open);
    fmt::print("bbx-sim: {} samples, {:.2f} s, {} crash(es), {} NMEA sentences, seed {}\n",
               result.samples.size(), result.truth.empty() ? 0.0 : result.truth.back().t_s,
               result.crashes.size(), result.nmea.size(), run_seed);
    return ExitCode::ok;
  });
}
