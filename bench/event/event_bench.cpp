// bbx-event's work on a full 127 s dump (12,720 samples, testdata/rig/simulation_1): parse,
// calibrate, mounting estimate and event analysis, as the app does them (no file writes).
#include <benchmark/benchmark.h>

#include <bbx/calib/imu_model.hpp>
#include <bbx/event/analysis.hpp>
#include <bbx/event/capture.hpp>
#include <bbx/event/report.hpp>
#include <bbx/parse/dump.hpp>
#include <bbx/vehicle/mounting.hpp>

namespace {

void BM_EventFullDump(benchmark::State& state) {
  const std::string bytes = bbx::parse::read_file_bytes(BBX_BENCH_DUMP);
  for (auto _ : state) {
    const auto dump = bbx::parse::parse_dump(bytes);
    const auto samples = bbx::calib::apply_calibration(bbx::calib::Calibration{}, dump.imu.samples);
    auto m = bbx::vehicle::estimate_mounting(samples, dump.gps.records);
    if (!m.valid) m = bbx::vehicle::seed_mounting();
    const auto a = bbx::event::analyze(samples, dump.gps.records, bbx::event::capture_info(dump, "bench"), m);
    benchmark::DoNotOptimize(bbx::event::event_json(a));
    state.counters["samples"] = static_cast<double>(dump.imu.samples.size());
  }
}
BENCHMARK(BM_EventFullDump)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
