// libFuzzer harness for the whole parse entry point and the output writers: no input may crash,
// leak, hang, trip a sanitizer or break the line accounting (docs/dump-format.md section 8).
#include <bbx/parse/dump.hpp>
#include <bbx/parse/export.hpp>

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string_view>

namespace {

bool reconciles(const bbx::parse::ParseResult& r) {
  std::size_t sum = r.counts.structural + r.counts.console + r.counts.unknown;
  for (const auto s : bbx::parse::all_sections) {
    const auto& c = r.counts.of(s);
    if (c.lines != c.accepted + c.rejected) return false;
    sum += c.lines + c.blank;
  }
  return sum == r.counts.total_lines;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const bbx::parse::ParseResult r = bbx::parse::parse_dump(bytes);
  if (!reconciles(r)) __builtin_trap();
  for (const auto& d : r.diagnostics) {
    if (d.line > r.counts.total_lines || d.message.empty()) __builtin_trap();
  }
  std::ostringstream sink;
  bbx::parse::write_imu_csv(sink, r);
  bbx::parse::write_gps_csv(sink, r);
  sink << bbx::parse::factory_json(r) << bbx::parse::poweron_json(r)
       << bbx::parse::report_json(r, {});
  return 0;
}
