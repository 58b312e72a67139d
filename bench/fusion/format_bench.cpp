// The orientation CSV's number formatting: the exact fixed-point formatter behind the one seam
// `append_fixed` (libs/fusion/src/fixed_format.cpp) against its reference, fmt's "{:.Nf}", on the
// same 100,000 rows (9 numbers each, as bbx-fuse writes them). bench/README.md turns the
// difference into the end-to-end share of a bbx-fuse run.
#include <benchmark/benchmark.h>

#include <random>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include <bbx/fusion/orientation_csv.hpp>

namespace {

std::vector<bbx::fusion::OrientationSample> rows(std::size_t n) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<bbx::fusion::OrientationSample> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    auto& s = out[i];
    s.index = static_cast<std::uint32_t>(i);
    s.t_s = static_cast<double>(i) * 0.01;
    s.nwu_from_f = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
    s.euler = {180.0 * u(rng), 90.0 * u(rng), 180.0 * u(rng)};
  }
  return out;
}

// Reference: every number through fmt's "{:.Nf}", buffered and flushed like the writer.
void BM_OrientationRows100kFmt(benchmark::State& state) {
  const auto r = rows(100000);
  for (auto _ : state) {
    std::ostringstream out;
    fmt::memory_buffer b;
    for (const auto& s : r) {
      const auto& q = s.nwu_from_f;
      fmt::format_to(fmt::appender(b),
                     "{},{:.6f},{:.15f},{:.15f},{:.15f},{:.15f},{:.9f},{:.9f},{:.9f}\n", s.index,
                     s.t_s, q.w(), q.x(), q.y(), q.z(), s.euler.roll_deg, s.euler.pitch_deg,
                     s.euler.yaw_deg);
      if (b.size() >= (std::size_t{1} << 20)) {
        out.write(b.data(), static_cast<std::streamsize>(b.size()));
        b.clear();
      }
    }
    out.write(b.data(), static_cast<std::streamsize>(b.size()));
    benchmark::DoNotOptimize(out.tellp());
  }
}
BENCHMARK(BM_OrientationRows100kFmt)->Unit(benchmark::kMillisecond);

// The library's writer (append_fixed behind the seam).
void BM_OrientationRows100kWriter(benchmark::State& state) {
  const auto r = rows(100000);
  for (auto _ : state) {
    std::ostringstream out;
    bbx::fusion::OrientationCsvWriter w(out);
    for (const auto& s : r) w.write(s);
    w.finish();
    benchmark::DoNotOptimize(out.tellp());
  }
}
BENCHMARK(BM_OrientationRows100kWriter)->Unit(benchmark::kMillisecond);

}  // namespace
