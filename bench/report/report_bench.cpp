// bbx-report's work on the bundled frontal crash (testdata/rig/city_drive_frontal_crash, 6,903
// samples) with the factory dump: every step, the HTML and the machine outputs (no file writes,
// no PDF step). Issue 15's goal: the whole CLI <= 2 s wall.
#include <benchmark/benchmark.h>

#include <bbx/io/input.hpp>
#include <bbx/report/report.hpp>

namespace {

void BM_ReportFrontalCrash(benchmark::State& state) {
  const auto dump = bbx::io::read_input(BBX_BENCH_RIG "/city_drive_frontal_crash/dump.txt");
  const auto factory = bbx::io::read_input(BBX_BENCH_RIG "/factory_calibration/dump.txt");
  bbx::report::ReportParams params;
  params.analysis_date = "2026-12-16";
  for (auto _ : state) {
    const auto r = bbx::report::make_report({&dump, nullptr, &factory}, params);
    benchmark::DoNotOptimize(r.files.front().second.data());
    state.counters["html_bytes"] = static_cast<double>(r.files.front().second.size());
  }
}
BENCHMARK(BM_ReportFrontalCrash)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
