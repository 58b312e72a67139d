// libFuzzer harness for bbx-parse's output writers on whatever the parser makes of an input:
// gps.csv, factory.json, poweron.json, parse-report.json and imu.csv without its SI columns. No
// input may crash, leak, hang or trip a sanitizer, and the JSON writers must not throw (nlohmann
// throws on text that is not UTF-8).
// imu.csv's SI columns are left out: their number cache (libs/parse number_text.hpp, G9Cache)
// zeroes 9 x 65536 slots (18.9 MB) on every call, ~200 ms under ASan, which would leave this target
// at ~5 exec/s (fuzz/README.md). That path is a pure function of (raw count, value), checked
// against fmt in tests/parse/imu_csv_test.cpp.
#include <bbx/parse/dump.hpp>
#include <bbx/parse/export.hpp>

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string_view>

#include "reconciles.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const bbx::parse::ParseResult r = bbx::parse::parse_dump(bytes);
  if (!bbx::fuzz::reconciles(r)) __builtin_trap();
  std::ostringstream sink;
  bbx::parse::ImuCsvColumns columns = bbx::parse::ImuCsvColumns::all();
  columns.accel_si = columns.gyro_si = columns.mag_si = false;
  bbx::parse::write_imu_csv(sink, r.imu.samples, columns);
  bbx::parse::write_gps_csv(sink, r);
  sink << bbx::parse::factory_json(r) << bbx::parse::poweron_json(r)
       << bbx::parse::report_json(r, {});
  return 0;
}
