// DumpWriter against an independent reference: the example of docs/dump-format.md section 10,
// whose checksums were computed by a separate (Python, bitwise) implementation.
#include <bbx/parse/dump.hpp>
#include <bbx/parse/dump_writer.hpp>

#include <random>
#include <string>

#include <gtest/gtest.h>

#include "test_paths.hpp"

namespace {

using namespace bbx::parse;

std::string doc_example() {
  const std::string doc =
      bbx::parse::test::read(bbx::parse::test::source_dir() / "docs" / "dump-format.md");
  const auto sec = doc.find("## 10. Example");
  const auto b = doc.find("#[bbx 1]#", sec);
  const auto e = doc.find("#[end]#", b);
  return doc.substr(b, e - b) + "#[end]#\n";
}

TEST(DumpWriter, ReproducesDocExampleByteForByte) {
  std::string out;
  DumpWriter w(out);
  w.version_line();
  w.begin(SectionId::m);
  const std::pair<const char*, std::int64_t> header[] = {
      {"sample_period_us", 10000}, {"smplrt_div", 9}, {"gyro_dlpf_cfg", 6},
      {"accel_dlpf_cfg", 6}, {"accel_fs_code", 2}, {"gyro_fs_code", 3}, {"mag_bits", 16},
      {"mag_mode", 6}, {"asa_x", 179}, {"asa_y", 180}, {"asa_z", 167}, {"record_bytes", 18},
      {"ring_start_address", 0}, {"ring_end_address", 72}, {"first_address", 36},
      {"last_address", 18}, {"trigger_address", 0}};
  for (const auto& [name, value] : header) w.field(name, value);
  w.imu_record(0, 0, {-120, 85, 4101, -3, 12, 7, 210, -45, -1630});
  w.imu_record(1, 18, {-118, 88, 4099, -2, 11, 7, 211, -44, -1628});
  w.imu_record(2, 36, {-121, 84, 4098, -3, 12, 8, 209, -45, -1631});
  w.imu_record(3, 54, {-119, 86, 4100, -3, 12, 7, 210, -46, -1630});
  EXPECT_EQ(w.records_in_section(), 21u);
  w.end();
  w.end_marker();
  EXPECT_EQ(out, doc_example());
}

TEST(DumpWriter, MisuseThrows) {
  std::string out;
  DumpWriter w(out);
  EXPECT_THROW(w.record("x 1"), std::logic_error);
  EXPECT_THROW(w.end(), std::logic_error);
  w.begin(SectionId::f);
  EXPECT_THROW(w.begin(SectionId::l), std::logic_error);
}

TEST(DumpWriter, RoundTripRandomSamplesCrlfAndLegacy) {
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> v(-32768, 32767);
  for (const bool crlf : {false, true}) {
    for (const bool checksums : {true, false}) {
      std::string out;
      DumpWriter w(out, {crlf, checksums});
      w.version_line();
      w.begin(SectionId::m);
      const std::pair<const char*, std::int64_t> header[] = {
          {"sample_period_us", 10000}, {"smplrt_div", 9}, {"gyro_dlpf_cfg", 6},
          {"accel_dlpf_cfg", 6}, {"accel_fs_code", 0}, {"gyro_fs_code", 0}, {"mag_bits", 16},
          {"mag_mode", 6}, {"asa_x", 128}, {"asa_y", 128}, {"asa_z", 128}, {"record_bytes", 18},
          {"ring_start_address", 0}, {"ring_end_address", 18 * 50}, {"first_address", 0},
          {"last_address", 18 * 49}, {"trigger_address", -1}};
      for (const auto& [name, value] : header) w.field(name, value);
      std::vector<std::array<std::int16_t, 9>> truth(50);
      for (std::uint32_t s = 0; s < 50; ++s) {
        for (auto& c : truth[s]) c = static_cast<std::int16_t>(v(rng));
        w.imu_record(s, 18 * s, truth[s]);
      }
      w.end();
      w.end_marker();
      const ParseResult r = parse_dump(out);
      EXPECT_EQ(r.error_count(), 0u);
      ASSERT_EQ(r.imu.samples.size(), 50u);
      for (std::uint32_t s = 0; s < 50; ++s) {
        EXPECT_EQ(r.imu.samples[s].accel_raw.xyz[0], truth[s][0]);
        EXPECT_EQ(r.imu.samples[s].mag_raw.xyz[2], truth[s][8]);
        EXPECT_EQ((r.imu.samples[s].flags & bbx::imu::flag_no_checksum) != 0, !checksums);
      }
    }
  }
}

}  // namespace
