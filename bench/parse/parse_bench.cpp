// Parse throughput on a generated dump of >= 100 MB of m records (issue 2 goal: >= 300 MB/s,
// single thread). The dump is generated in memory with DumpWriter at start-up (fixed seed).
#include <cstdint>
#include <string>

#include <benchmark/benchmark.h>

#include "big_dump.hpp"

namespace {

using bbx::parse::bench::big_dump;

void BM_ParseDumpMRecords(benchmark::State& state) {
  const std::string& dump = big_dump();
  std::size_t samples = 0;
  for (auto _ : state) {
    const bbx::parse::ParseResult r = bbx::parse::parse_dump(dump);
    samples = r.imu.samples.size();
    if (r.error_count() != 0) state.SkipWithError("generated dump did not parse cleanly");
    benchmark::DoNotOptimize(r.imu.samples.data());
  }
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(dump.size()));
  state.counters["dump_MB"] = static_cast<double>(dump.size()) / 1e6;
  state.counters["samples"] = static_cast<double>(samples);
}
// CPU time (the default) is reported: the machine is shared, wall time depends on the load.
BENCHMARK(BM_ParseDumpMRecords)->Unit(benchmark::kMillisecond)->MinTime(5.0);

}  // namespace

BENCHMARK_MAIN();
