// testdata/dump-full.txt: all four sections, a 20-slot ring that wrapped (oldest slot 7, newest
// slot 6) with the trigger at slot 2. Expected values are worked out by hand from the values in
// testdata/make_testdata.py and the datasheet scales (docs/dump-format.md 6.2).
#include <bbx/parse/dump.hpp>

#include <cmath>

#include <gtest/gtest.h>

#include "test_paths.hpp"

namespace {

using namespace bbx::parse;
using bbx::parse::test::testdata;

class FullDump : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { r_ = new ParseResult(parse_dump_file(testdata("dump-full.txt"))); }
  static void TearDownTestSuite() { delete r_; }
  static ParseResult* r_;
};
ParseResult* FullDump::r_ = nullptr;

TEST_F(FullDump, NoDiagnosticsAndCounts) {
  const ParseResult& r = *r_;
  EXPECT_TRUE(r.diagnostics.empty()) << r.diagnostics.front().message;
  EXPECT_TRUE(r.is_dump);
  EXPECT_TRUE(r.version_line_seen);
  EXPECT_TRUE(r.end_marker_seen);
  EXPECT_EQ(r.format_version, 1);
  EXPECT_EQ(r.counts.total_lines, 201u);
  EXPECT_EQ(r.counts.structural, 10u);  // version, 4 begin, 4 end, #[end]#
  EXPECT_EQ(r.counts.console, 5u);      // 3 before, 1 between f and l, 1 after
  EXPECT_EQ(r.counts.f.lines, 92u);
  EXPECT_EQ(r.counts.l.lines, 47u);
  EXPECT_EQ(r.counts.m.lines, 37u);     // 17 header + 20 samples
  EXPECT_EQ(r.counts.g.lines, 10u);     // 5 header + 5 messages
  EXPECT_EQ(r.counts.m.declared, 37u);
  EXPECT_TRUE(bbx::parse::test::counts_reconcile(r));
  EXPECT_TRUE(bbx::parse::test::records_accounted(r));
}

TEST_F(FullDump, UnrollsWrappedRingWithTriggerAtZero) {
  const ImuLog& imu = r_->imu;
  ASSERT_EQ(imu.samples.size(), 20u);
  EXPECT_TRUE(imu.chronological);
  EXPECT_EQ(imu.expected_samples, 20u);
  EXPECT_EQ(imu.missing_samples, 0u);
  // Chronological slot order 7, 8, ..., 19, 0, 1, ..., 6.
  for (std::size_t k = 0; k < 20; ++k) {
    EXPECT_EQ(imu.samples[k].index, (7 + k) % 20) << k;
    EXPECT_EQ(imu.samples[k].sram_address, 18 * ((7 + k) % 20)) << k;
  }
  // Trigger at slot 2 = position 15: t_s = (pos - 15) * 0.01 s.
  ASSERT_TRUE(imu.trigger_sample.has_value());
  EXPECT_EQ(*imu.trigger_sample, 15u);
  EXPECT_EQ(imu.samples[15].index, 2u);
  EXPECT_EQ(imu.samples[15].t_s, 0.0);
  EXPECT_TRUE(imu.samples[15].flags & bbx::imu::flag_trigger);
  EXPECT_NEAR(imu.samples[0].t_s, -0.15, 1e-12);
  EXPECT_NEAR(imu.samples[19].t_s, 0.04, 1e-12);
  EXPECT_EQ(imu.samples[0].line, 149u + 17u + 7u + 1u);  // slot 7's line in the file
}

TEST_F(FullDump, ConvertsTriggerSampleWithDatasheetScales) {
  const bbx::imu::ImuSample& s = r_->imu.samples[15];  // slot 2
  EXPECT_EQ(s.accel_raw.xyz[0], 20000);
  // +-8 g: 4096 LSB/g; 20000 / 4096 * 9.80665
  EXPECT_NEAR(s.accel_mps2.x(), 47.884033203125, 1e-9);
  // +-2000 dps: 16.4 LSB/dps; gx = 2 - 10 = -8
  EXPECT_NEAR(s.gyro_rads.x(), -0.008513801229240633, 1e-12);
  // 16-bit 0.15 uT/LSB with ASA (179, 180, 167): hx 202, hy -45, hz -1628
  EXPECT_NEAR(s.mag_uT.x(), 36.336328125, 1e-9);
  EXPECT_NEAR(s.mag_uT.y(), -8.12109375, 1e-9);
  EXPECT_NEAR(s.mag_uT.z(), -281.40234375, 1e-9);
}

TEST_F(FullDump, SaturationAndOverflowFlags) {
  const auto& samples = r_->imu.samples;
  const bbx::imu::ImuSample& s3 = samples[16];  // slot 3: az 32767, gx -32768
  EXPECT_EQ(s3.index, 3u);
  EXPECT_EQ(s3.flags, static_cast<std::uint32_t>(bbx::imu::flag_accel_saturated |
                                                 bbx::imu::flag_gyro_saturated));
  const bbx::imu::ImuSample& s4 = samples[17];  // slot 4: hx 32765 > 32760
  EXPECT_EQ(s4.flags, static_cast<std::uint32_t>(bbx::imu::flag_mag_overflow));
  EXPECT_EQ(samples[0].flags, 0u);
}

TEST_F(FullDump, FactoryAndPowerOnFields) {
  const NamedRecord& f = r_->factory;
  EXPECT_TRUE(f.present);
  EXPECT_EQ(f.yes_no("factory_calibrated"), true);
  EXPECT_EQ(f.text("place"), "Brasilia");
  EXPECT_EQ(f.text("gravity_local_text"), "9.7808439");
  EXPECT_EQ(f.integer("asa_z"), 167);
  EXPECT_EQ(f.integer("sum_az_raw"), 18532 * 256);
  EXPECT_EQ(f.integer("six_z_down_raw"), -14236);
  EXPECT_EQ(f.integer("mag_st_hz_raw"), -737);
  const NamedRecord& l = r_->poweron;
  EXPECT_EQ(l.yes_no("crashed"), true);
  EXPECT_EQ(l.yes_no("interrupted_by_user"), false);
  EXPECT_EQ(l.yes_no("trigger_fired_ax"), true);
  EXPECT_EQ(l.integer("last_mpu_address"), 108);
  EXPECT_EQ(l.integer("trigger_limit_gz_dps"), 1000);
  EXPECT_EQ(l.text("crash_time"), "153012.250");
  EXPECT_EQ(l.integer("crash_time"), std::nullopt);  // text field has no integer
}

TEST_F(FullDump, GpsRecordsDecodedAndTimed) {
  const GpsLog& g = r_->gps;
  ASSERT_EQ(g.records.size(), 5u);
  const GpsRecord& a = g.records[0];
  EXPECT_TRUE(a.valid_fix);
  EXPECT_NEAR(*a.lat_deg, -15.78539, 1e-9);   // 15 deg 47.1234' S
  EXPECT_NEAR(*a.lon_deg, -47.87613, 1e-9);   // 047 deg 52.5678' W
  EXPECT_NEAR(*a.speed_kmh, 40.0, 1e-12);
  EXPECT_NEAR(*a.altitude_m, 1172.0, 1e-12);
  EXPECT_EQ(a.satellites, 9);
  EXPECT_EQ(a.raw("latitude"), "1547.1234");
  // MPU slot 8 is position 1: (1 - 15) * 0.01
  ASSERT_TRUE(a.t_s.has_value());
  EXPECT_NEAR(*a.t_s, -0.14, 1e-12);
  const GpsRecord& v = g.records[4];  // void message
  EXPECT_FALSE(v.valid_fix);
  EXPECT_FALSE(v.lat_deg.has_value());
  EXPECT_EQ(v.raw("latitude"), "");
  EXPECT_EQ(v.satellites, 0);
  EXPECT_NEAR(*v.t_s, 0.02, 1e-12);  // MPU slot 4, position 17
}

TEST_F(FullDump, Sha256OfInputBytes) {
  // Independent check of the EVP wrapper: FIPS 180-2 "abc" vector through a one-line dump name.
  const ParseResult abc = parse_dump("abc");
  EXPECT_EQ(abc.input_sha256, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(r_->input_sha256.size(), 64u);
}

TEST(ParseDump, UnreadableFileThrowsReadError) {
  EXPECT_THROW((void)parse_dump_file(testdata("no-such-file.txt")), ReadError);
  EXPECT_THROW((void)parse_dump_file(testdata("corrupt")), ReadError);
}

TEST(ParseDump, LegacyNoChecksumAcceptedButFlagged) {
  const ParseResult r = parse_dump_file(testdata("dump-legacy-nochecksum.txt"));
  EXPECT_EQ(r.error_count(), 0u);
  ASSERT_EQ(r.imu.samples.size(), 4u);
  for (const auto& s : r.imu.samples) EXPECT_TRUE(s.flags & bbx::imu::flag_no_checksum);
  EXPECT_TRUE(bbx::parse::test::has_diag(r, DiagKind::no_count, 25));
  EXPECT_FALSE(r.imu.header.find("asa_x")->checksummed);
}

TEST(ParseDump, CrlfEqualsLf) {
  const ParseResult lf = parse_dump_file(testdata("dump-small.txt"));
  const ParseResult crlf = parse_dump_file(testdata("corrupt/crlf.txt"));
  EXPECT_EQ(crlf.error_count(), 0u);
  EXPECT_EQ(crlf.warning_count(), 0u);
  ASSERT_EQ(lf.imu.samples.size(), crlf.imu.samples.size());
  for (std::size_t i = 0; i < lf.imu.samples.size(); ++i) {
    EXPECT_EQ(lf.imu.samples[i].accel_raw, crlf.imu.samples[i].accel_raw);
    EXPECT_EQ(lf.imu.samples[i].t_s, crlf.imu.samples[i].t_s);
  }
  EXPECT_NE(lf.input_sha256, crlf.input_sha256);
}

TEST(ParseDump, NoTriggerTimeStartsAtOldestSample) {
  const ParseResult r = parse_dump_file(testdata("dump-small.txt"));
  ASSERT_EQ(r.imu.samples.size(), 4u);
  EXPECT_FALSE(r.imu.trigger_sample.has_value());
  EXPECT_EQ(r.imu.samples[0].t_s, 0.0);
  EXPECT_NEAR(r.imu.samples[3].t_s, 0.03, 1e-12);
  // +-2 g: 16384 LSB/g -> az 16384 is exactly 1 g; ASA 128 -> factor 1.
  EXPECT_DOUBLE_EQ(r.imu.samples[2].accel_mps2.z(), 9.80665);
  EXPECT_DOUBLE_EQ(r.imu.samples[2].mag_uT.z(), -400 * 0.15);
}

}  // namespace
