// imu.csv writing: the library writer (exact formatters of libs/parse/src/number_text.hpp, the
// seam) against its reference, fmt's {:.9g} / {:.6f} per number, on the bench dump's 1.9 M
// samples. The output goes to a stream that only counts bytes, so only formatting is timed.
#include <cstdint>
#include <iterator>
#include <ostream>
#include <streambuf>
#include <string>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <bbx/parse/imu_csv.hpp>

#include "big_dump.hpp"

namespace {

class CountingBuf : public std::streambuf {
 public:
  std::size_t bytes = 0;

 protected:
  std::streamsize xsputn(const char*, std::streamsize n) override {
    bytes += static_cast<std::size_t>(n);
    return n;
  }
  int_type overflow(int_type ch) override {
    ++bytes;
    return traits_type::not_eof(ch);
  }
};

const bbx::parse::ParseResult& parsed() {
  static const bbx::parse::ParseResult r = bbx::parse::parse_dump(bbx::parse::bench::big_dump());
  return r;
}

// Times write(out, samples) into a byte-counting stream.
template <class Write>
void run(benchmark::State& state, Write write) {
  const auto& r = parsed();
  std::size_t bytes = 0;
  for (auto _ : state) {
    CountingBuf buf;
    std::ostream out(&buf);
    write(out, r);
    bytes = buf.bytes;
  }
  state.SetBytesProcessed(state.iterations() *
                          static_cast<std::int64_t>(bbx::parse::bench::big_dump().size()));
  state.counters["csv_MB"] = static_cast<double>(bytes) / 1e6;
}

void BM_WriteImuCsv(benchmark::State& state) {
  run(state, [](std::ostream& out, const bbx::parse::ParseResult& r) {
    bbx::parse::write_imu_csv(out, r);
  });
}
BENCHMARK(BM_WriteImuCsv)->Unit(benchmark::kMillisecond)->MinTime(3.0);

// Reference: every number through fmt, buffered and flushed per MiB like the writer.
void BM_WriteImuCsvFmt(benchmark::State& state) {
  run(state, [](std::ostream& out, const bbx::parse::ParseResult& r) {
    std::string b;
    for (const auto& s : r.imu.samples) {
      auto it = std::back_inserter(b);
      fmt::format_to(it, "{},{:.6f}", s.index, s.t_s);
      for (const Eigen::Vector3d* v : {&s.accel_mps2, &s.gyro_rads, &s.mag_uT})
        fmt::format_to(it, ",{:.9g},{:.9g},{:.9g}", (*v)[0], (*v)[1], (*v)[2]);
      for (const bbx::imu::RawTriple* t : {&s.accel_raw, &s.gyro_raw, &s.mag_raw})
        fmt::format_to(it, ",{},{},{}", t->xyz[0], t->xyz[1], t->xyz[2]);
      fmt::format_to(it, ",{},{},{}\n", s.flags, s.sram_address, s.line);
      if (b.size() >= (std::size_t{1} << 20)) {
        out.write(b.data(), static_cast<std::streamsize>(b.size()));
        b.clear();
      }
    }
    out.write(b.data(), static_cast<std::streamsize>(b.size()));
  });
}
BENCHMARK(BM_WriteImuCsvFmt)->Unit(benchmark::kMillisecond)->MinTime(3.0);

}  // namespace
