// bbx::nav forward filter + RTS smoother on a 127 s drive (12,720 samples at 100 Hz), simulated
// (testdata/scenarios/simulation_1.json is 127.2 s of the thesis's drive; here the nav_hill_climb
// drive is repeated to 12,720 samples). Reports ns per sample for the forward step and the
// smoother step separately (the library's internal stages, libs/nav/src), and for the whole
// navigate() call (setup + forward + smoother + the per-sample outputs).
#include <benchmark/benchmark.h>

#include <bbx/calib/calibration.hpp>
#include <bbx/calib/imu_model.hpp>
#include <bbx/nav/navigate.hpp>
#include <bbx/sim/scenario_json.hpp>
#include <bbx/sim/offline_run.hpp>

#include "../../tests/nav/sim_drive.hpp"
#include "setup.hpp"

namespace {

struct Input {
  std::vector<bbx::imu::ImuSample> samples;
  std::vector<bbx::nav::GpsFix> gps;
  Eigen::Matrix3d body_from_mpu;
  std::optional<bbx::nav::ImuFilterDelay> delay;
  [[nodiscard]] bbx::nav::NavInput nav_input() const { return {samples, gps, body_from_mpu, std::nullopt, delay}; }
};

const Input& input() {
  static const Input in = [] {
    auto scenario = bbx::sim::load_scenario_file(std::string(BBX_TESTDATA_DIR) + "/scenarios/nav_hill_climb.json");
    // Stretch the final rest so the run has 12,720 samples (127.2 s).
    auto& last = std::get<bbx::sim::PoseSegment>(scenario.segments.back());
    last.duration_s += 127.2 - scenario.duration_s() + 0.005;
    const auto sim = bbx::sim::simulate(scenario, scenario.seed);
    Input r;
    // Calibrated as bbx-nav's input is (--calib): with the simulator's true errors.
    r.samples = bbx::calib::apply_calibration(navtest::true_calibration(sim.errors), sim.samples);
    if (r.samples.size() > 12720) r.samples.resize(12720);
    r.gps = navtest::firmware1_gps(sim, scenario);
    r.body_from_mpu = scenario.body_from_mpu;
    r.delay = bbx::nav::imu_filter_delay(scenario.sensor.dlpf_code, scenario.sensor.accel_dlpf_code);
    return r;
  }();
  return in;
}

bbx::nav::NavParams params() {
  bbx::nav::NavParams p;
  p.earth_rotation = false;
  return p;
}

void per_sample(benchmark::State& state, std::size_t n) {
  state.counters["samples"] = static_cast<double>(n);
  state.counters["ns_per_sample"] = benchmark::Counter(
      static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// Forward filter alone: strapdown per sample, covariance and updates per block.
void BM_NavForward(benchmark::State& state) {
  const auto p = params();
  const auto setup = bbx::nav::detail::prepare(input().nav_input(), p);
  for (auto _ : state) {
    auto f = bbx::nav::detail::run_forward(setup.prepared, p);
    benchmark::DoNotOptimize(f.nodes.data());
  }
  per_sample(state, setup.prepared.t_s.size());
}
BENCHMARK(BM_NavForward)->Unit(benchmark::kMillisecond);

// RTS smoother alone: backward over the nodes, then every sample's smoothed state (re-integrated
// from the smoothed node, the mismatch spread over the block), as navigate() does.
void BM_NavSmoother(benchmark::State& state) {
  const auto p = params();
  const auto setup = bbx::nav::detail::prepare(input().nav_input(), p);
  const auto fwd = bbx::nav::detail::run_forward(setup.prepared, p);
  std::vector<bbx::nav::detail::Nominal> block;
  for (auto _ : state) {
    auto s = bbx::nav::detail::run_smoother(setup.prepared, p, fwd);
    for (std::size_t k = 1; k < fwd.nodes.size(); ++k) {
      bbx::nav::detail::smoothed_block_states(setup.prepared, fwd, s, k, block);
      benchmark::DoNotOptimize(block.data());
    }
  }
  per_sample(state, setup.prepared.t_s.size());
}
BENCHMARK(BM_NavSmoother)->Unit(benchmark::kMillisecond);

// Setup alone (body-frame samples, clip marks, GPS epochs, IGRF, initial state).
void BM_NavPrepare(benchmark::State& state) {
  const auto p = params();
  for (auto _ : state) {
    auto s = bbx::nav::detail::prepare(input().nav_input(), p);
    benchmark::DoNotOptimize(s.prepared.t_s.data());
  }
  per_sample(state, input().samples.size());
}
BENCHMARK(BM_NavPrepare)->Unit(benchmark::kMillisecond);

// The whole public call: setup, forward, smoother, the smoothed NavSample per sample.
void BM_NavigateForwardAndSmoother(benchmark::State& state) {
  const Input& in = input();
  const auto p = params();
  std::size_t fallbacks = 0;
  for (auto _ : state) {
    auto r = bbx::nav::navigate(in.nav_input(), p);
    benchmark::DoNotOptimize(r.smoothed.data());
    fallbacks = r.smoother_fallbacks;
  }
  per_sample(state, in.samples.size());
  // A smoother block that falls back to the forward estimate skips its gain: the time only counts
  // with none.
  state.counters["smoother_fallbacks"] = static_cast<double>(fallbacks);
}
BENCHMARK(BM_NavigateForwardAndSmoother)->Unit(benchmark::kMillisecond);

// The same with NavResult::forward filled too (NavParams::forward_samples, as the tests use it).
void BM_NavigateWithForwardSamples(benchmark::State& state) {
  const Input& in = input();
  auto p = params();
  p.forward_samples = true;
  for (auto _ : state) {
    auto r = bbx::nav::navigate(in.nav_input(), p);
    benchmark::DoNotOptimize(r.forward.data());
  }
  per_sample(state, in.samples.size());
}
BENCHMARK(BM_NavigateWithForwardSamples)->Unit(benchmark::kMillisecond);

// The public call with the measurement noises estimated from the innovations (up to 3 extra
// forward passes before the final one, NavParams::noise_adapt_passes; docs/nav.md).
void BM_NavigateWithNoiseAdaptation(benchmark::State& state) {
  const Input& in = input();
  auto p = params();
  p.noise_adapt_passes = 3;
  int passes = 0;
  for (auto _ : state) {
    auto r = bbx::nav::navigate(in.nav_input(), p);
    passes = r.noise_adapt_passes;
    benchmark::DoNotOptimize(r.smoothed.data());
  }
  state.counters["adapt_passes"] = passes;
  per_sample(state, in.samples.size());
}
BENCHMARK(BM_NavigateWithNoiseAdaptation)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
