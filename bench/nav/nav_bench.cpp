// bbx::nav forward filter + RTS smoother on a 127 s drive (12,720 samples at 100 Hz), simulated
// (testdata/scenarios/simulation_1.json is 127.2 s of the thesis's drive; here the nav_hill_climb
// drive is repeated to 12,720 samples). Reports ns per sample for the whole navigate() call.
#include <benchmark/benchmark.h>

#include <bbx/calib/imu_model.hpp>
#include <bbx/nav/navigate.hpp>
#include <bbx/sim/scenario_json.hpp>
#include <bbx/sim/offline_run.hpp>

#include "../../tests/nav/sim_drive.hpp"

namespace {

struct Input {
  std::vector<bbx::imu::ImuSample> samples;
  std::vector<bbx::nav::GpsFix> gps;
  Eigen::Matrix3d body_from_mpu;
};

const Input& input() {
  static const Input in = [] {
    auto scenario = bbx::sim::load_scenario_file(std::string(BBX_TESTDATA_DIR) + "/scenarios/nav_hill_climb.json");
    // Stretch the final rest so the run has 12,720 samples (127.2 s).
    auto& last = std::get<bbx::sim::PoseSegment>(scenario.segments.back());
    last.duration_s += 127.2 - scenario.duration_s() + 0.005;
    const auto sim = bbx::sim::simulate(scenario, scenario.seed);
    Input r;
    r.samples = sim.samples;
    if (r.samples.size() > 12720) r.samples.resize(12720);
    r.gps = navtest::firmware1_gps(sim, scenario);
    r.body_from_mpu = scenario.body_from_mpu;
    return r;
  }();
  return in;
}

void BM_NavigateForwardAndSmoother(benchmark::State& state) {
  const Input& in = input();
  bbx::nav::NavParams p;
  p.earth_rotation = false;
  for (auto _ : state) {
    auto r = bbx::nav::navigate({in.samples, in.gps, in.body_from_mpu, std::nullopt}, p);
    benchmark::DoNotOptimize(r.smoothed.data());
  }
  state.counters["samples"] = static_cast<double>(in.samples.size());
  state.counters["ns_per_sample"] = benchmark::Counter(static_cast<double>(in.samples.size()),
                                                       benchmark::Counter::kIsIterationInvariantRate |
                                                           benchmark::Counter::kInvert);
}
BENCHMARK(BM_NavigateForwardAndSmoother)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
