// GPS fix times on the IMU time base (docs/dump-format.md "GPS fix time"), from hand-built records
// whose stamps are chosen so the expected instant follows from the documented rule alone.
#include <gtest/gtest.h>

#include <bbx/parse/grammar.hpp>
#include <bbx/parse/records.hpp>

#include "gps_decode.hpp"
#include "section_logs.hpp"

namespace {

using bbx::parse::FixTimeSource;
using bbx::parse::GpsRecord;
using bbx::parse::GpsStamps;

// Header of every case: first_sample_number 100, trigger at position 50, 10 ms period, so sample
// number n is at t = (n - 150) * 0.01 s.
constexpr std::int64_t kFirst = 100, kTriggerPos = 50, kPeriodUs = 10000;

GpsRecord record(std::string utc, std::optional<std::int64_t> rmc, std::optional<std::int64_t> pps = {},
                 std::optional<std::int64_t> pps_offset_us = {}) {
  GpsRecord r;
  r.text[*bbx::parse::field_index(bbx::parse::gps_record_fields, "utc_time") - bbx::parse::gps_first_text_field] =
      utc;
  r.utc = bbx::parse::detail::decode_nmea_utc("010126", utc);  // as finish_gps decodes it
  GpsStamps s;
  s.rmc_sample = rmc;
  s.gga_sample = rmc ? std::optional<std::int64_t>(*rmc + 9) : std::nullopt;  // later: not the first
  s.pps_sample = pps;
  s.pps_offset_us = pps_offset_us;
  r.stamps = s;
  return r;
}

void assign(std::vector<GpsRecord>& v, int format = 2) {
  bbx::parse::detail::assign_fix_times(v, format, kFirst, kTriggerPos, kPeriodUs);
}

TEST(GpsFixTime, Format1IsTheRecordStampLessTheRmcDelay) {
  std::vector<GpsRecord> v(2);
  v[0].t_s = 2.0;
  bbx::parse::detail::assign_fix_times(v, 1, std::nullopt, std::nullopt, kPeriodUs);
  ASSERT_TRUE(v[0].fix_t_s);
  EXPECT_DOUBLE_EQ(*v[0].fix_t_s, 2.0 - 0.125);
  EXPECT_DOUBLE_EQ(v[0].fix_t_sigma_s, 0.015);
  EXPECT_EQ(v[0].fix_time_source, FixTimeSource::record_stamp);
  EXPECT_FALSE(v[1].fix_t_s);  // untimed record: no fix time
  EXPECT_EQ(v[1].fix_time_source, FixTimeSource::none);
}

TEST(GpsFixTime, PpsEdgePlusItsOffsetPlusTheFractionOfTheSecond) {
  struct Case {
    const char* utc;
    std::int64_t pps, offset_us;
    double expected_s;
  };
  for (const Case& c : {Case{"120000.000", 300, 2500, 1.5025}, Case{"120000", 150, 0, 0.0},
                        Case{"120001.500", 160, 9999, 0.1 + 0.009999 + 0.5}, Case{"235959.25", 140, 10, -0.1 + 1e-5 + 0.25}}) {
    std::vector<GpsRecord> v{record(c.utc, c.pps + 12, c.pps, c.offset_us)};
    assign(v);
    ASSERT_TRUE(v[0].fix_t_s) << c.utc;
    EXPECT_NEAR(*v[0].fix_t_s, c.expected_s, 1e-12) << c.utc;
    EXPECT_EQ(v[0].fix_time_source, FixTimeSource::pps);
    EXPECT_LE(v[0].fix_t_sigma_s, 1e-3);
  }
}

TEST(GpsFixTime, WithoutPpsTheLatencyMeasuredOnThisDumpsPpsEpochsIsUsed) {
  // Three PPS epochs whose earliest sentence comes 12, 13 and 12 samples (+ offset) after the PPS:
  // median latency 0.12 s - 0.002 s; then an epoch without PPS whose RMC is at sample 1000.
  std::vector<GpsRecord> v{record("120000.000", 212, 200, 2000), record("120001.000", 313, 300, 2000),
                           record("120002.000", 412, 400, 2000), record("120003.000", 1000)};
  assign(v);
  ASSERT_TRUE(v[3].fix_t_s);
  EXPECT_EQ(v[3].fix_time_source, FixTimeSource::sentence_stamp);
  EXPECT_NEAR(*v[3].fix_t_s, (1000 - 150) * 0.01 - (0.12 - 0.002), 1e-9);
  EXPECT_GE(v[3].fix_t_sigma_s, 0.01 / std::sqrt(12.0) - 1e-12);  // never below the stamp's bracket
  EXPECT_LT(v[3].fix_t_sigma_s, 0.02);
}

TEST(GpsFixTime, WithoutAnyPpsTheLatencyIsOnlyKnownToLieWithinTheSecond) {
  std::vector<GpsRecord> v{record("120000.000", 500), record("-", std::nullopt)};
  v[1].stamps->gga_sample.reset();
  assign(v);
  ASSERT_TRUE(v[0].fix_t_s);
  EXPECT_NEAR(*v[0].fix_t_s, (500 - 150) * 0.01 - 0.5, 1e-12);
  EXPECT_NEAR(v[0].fix_t_sigma_s, 1.0 / std::sqrt(12.0), 1e-4);
  EXPECT_FALSE(v[1].fix_t_s);  // no stamp at all
}

TEST(GpsFixTime, Format2WithoutTheSampleNumberOriginGivesNoTime) {
  std::vector<GpsRecord> v{record("120000.000", 212, 200, 2000)};
  bbx::parse::detail::assign_fix_times(v, 2, std::nullopt, kTriggerPos, kPeriodUs);
  EXPECT_FALSE(v[0].fix_t_s);
}

}  // namespace
