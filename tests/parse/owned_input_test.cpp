// parse_dump_owned (the parser releases the input behind its scan) against parse_dump on the
// same bytes: every output identical, on a dump large enough for many releases, with damage
// (diagnostics quote the damaged lines) spread over it.
#include <bbx/parse/dump.hpp>
#include <bbx/parse/export.hpp>

#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "../../bench/parse/big_dump.hpp"

namespace bbx::parse {
namespace {

std::string outputs(const ParseResult& r) {
  std::ostringstream imu, gps;
  write_imu_csv(imu, r);
  write_gps_csv(gps, r);
  return imu.str() + gps.str() + factory_json(r) + poweron_json(r) + health_json(r) +
         events_json(r) + report_json(r, {});
}

TEST(OwnedInput, SameResultAsTheViewOnALargeDamagedDump) {
  std::string dump = bench::generated_dump(300'000);  // ~19 MB: two 8 MiB release steps
  // Damage: a record line twice (duplicate slot) and foreign lines, spread over the m section.
  for (std::size_t pos = 3'000'000; pos < dump.size(); pos += 7'000'000) {
    const std::size_t a = dump.find('\n', pos) + 1;
    const std::size_t b = dump.find('\n', a) + 1;
    dump.insert(b, dump.substr(a, b - a) + "garbage # line \x01\xff\n");
  }
  // Damage: flip a digit of a record every ~5 MB (bad checksum, quoted in the report).
  for (std::size_t pos = 1'000'000; pos < dump.size(); pos += 5'000'000) {
    const std::size_t d = dump.find_first_of("123456789", pos);
    if (d != std::string::npos) dump[d] = dump[d] == '9' ? '1' : static_cast<char>(dump[d] + 1);
  }
  const ParseResult view = parse_dump(dump);
  ASSERT_GT(view.error_count(), 5u);
  ASSERT_GT(view.imu.samples.size(), 250'000u);
  std::string owned = dump;
  const ParseResult took = parse_dump_owned(std::move(owned));
  EXPECT_EQ(took.input_sha256, view.input_sha256);
  EXPECT_EQ(took.input_bytes, dump.size());
  EXPECT_EQ(outputs(took), outputs(view));
}

}  // namespace
}  // namespace bbx::parse
