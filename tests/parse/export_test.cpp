// Output files of bbx-parse (docs/bbx-parse.md): columns, keys, provenance.
#include <bbx/parse/dump.hpp>
#include <bbx/parse/export.hpp>
#include <bbx/parse/grammar_format2.hpp>

#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_paths.hpp"

namespace {

using namespace bbx::parse;

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  std::string l;
  while (std::getline(in, l)) out.push_back(l);
  return out;
}

TEST(Export, ImuCsvHeaderRowsAndValues) {
  const ParseResult r = parse_dump_file(bbx::parse::test::testdata("dump-full.txt"));
  std::ostringstream out;
  write_imu_csv(out, r);
  const auto lines = lines_of(out.str());
  ASSERT_EQ(lines.size(), 1u + 20u);
  EXPECT_EQ(lines[0],
            "index,t_s,ax_mps2,ay_mps2,az_mps2,gx_rads,gy_rads,gz_rads,mx_uT,my_uT,mz_uT,"
            "ax_raw,ay_raw,az_raw,gx_raw,gy_raw,gz_raw,mx_raw,my_raw,mz_raw,flags,sram_address,"
            "line");
  // Oldest sample: slot 7, raw (-113 78 4114 -3 12 -7 207 -45 -1623), t = -0.15 s.
  EXPECT_EQ(lines[1].substr(0, 17), "7,-0.150000,-0.27");
  EXPECT_NE(lines[1].find(",-113,78,4114,-3,12,-7,207,-45,-1623,0,126,174"), std::string::npos);
  // Trigger row: t_s 0 and flag 128; ax = 20000 / 4096 * 9.80665 = 47.884033203125 -> 9 digits.
  EXPECT_EQ(lines[1 + 15].substr(0, 22), "2,0.000000,47.8840332,");
  EXPECT_NE(lines[1 + 15].find(",128,36,169"), std::string::npos);
}

TEST(Export, GpsCsvKeepsRawText) {
  const ParseResult r = parse_dump_file(bbx::parse::test::testdata("dump-full.txt"));
  std::ostringstream out;
  write_gps_csv(out, r);
  const auto lines = lines_of(out.str());
  ASSERT_EQ(lines.size(), 1u + 5u);
  EXPECT_EQ(lines[0].substr(0, 60),
            "index,sram_address,mpu_address,t_s,valid_fix,lat_deg,lon_deg");
  EXPECT_EQ(lines[1].substr(0, 61),
            "0,229376,144,-0.140000,1,-15.785390000,-47.876130000,40,21.6,");
  EXPECT_NE(lines[1].find(",A,153010.000,240720,1547.1234,S,04752.5678,W,"), std::string::npos);
}

TEST(Export, ReportJsonKeys) {
  const ParseResult r = parse_dump_file(bbx::parse::test::testdata("corrupt/bad-checksum.txt"));
  const auto j = nlohmann::json::parse(report_json(r, ReportOptions{true}));
  EXPECT_EQ(j.at("input_sha256"), r.input_sha256);
  EXPECT_EQ(j.at("format_version"), 1);
  EXPECT_EQ(j.at("strict"), true);
  EXPECT_EQ(j.at("strict_ok"), false);
  EXPECT_EQ(j.at("counts").at("m").at("lines"), 21);
  EXPECT_EQ(j.at("counts").at("m").at("accepted"), 20);
  EXPECT_EQ(j.at("counts").at("m").at("rejected"), 1);
  const auto& d = j.at("diagnostics").at(0);
  EXPECT_EQ(d.at("severity"), "error");
  EXPECT_EQ(d.at("kind"), "bad_checksum");
  EXPECT_EQ(d.at("line"), 22);
  EXPECT_EQ(d.at("section"), "m");
  EXPECT_TRUE(d.contains("message"));
  EXPECT_TRUE(j.contains("bbx_version"));
  EXPECT_TRUE(j.contains("git_hash"));
}

TEST(Export, SectionJsonFieldsInTableOrderWithMeaning) {
  const ParseResult r = parse_dump_file(bbx::parse::test::testdata("dump-full.txt"));
  const auto f = nlohmann::ordered_json::parse(factory_json(r));
  EXPECT_EQ(f.at("input_sha256"), r.input_sha256);
  EXPECT_EQ(f.at("fields").begin().key(), "factory_calibrated");
  EXPECT_EQ(f.at("fields").at("factory_calibrated").at("meaning"), "yes");
  EXPECT_EQ(f.at("fields").at("place").at("value"), "Brasilia");
  const auto l = nlohmann::json::parse(poweron_json(r));
  EXPECT_EQ(l.at("fields").at("interrupted_by_user").at("value"), 20046);
  EXPECT_EQ(l.at("fields").at("interrupted_by_user").at("meaning"), "no");
  const ParseResult small = parse_dump_file(bbx::parse::test::testdata("dump-small.txt"));
  const auto absent = nlohmann::json::parse(factory_json(small));
  EXPECT_EQ(absent.at("present"), false);
  EXPECT_TRUE(absent.at("fields").at("date").is_null());
}

// Format 2: sections h and e, checked against the text of the bundled dump.
TEST(Export, HealthAndEventsOfAFormat2Dump) {
  const ParseResult r = parse_dump_file(bbx::parse::test::testdata("rig/e2e_short_crash/dump.txt"));
  ASSERT_EQ(r.format_version, 2);
  const auto h = nlohmann::ordered_json::parse(health_json(r));
  EXPECT_EQ(h.at("section"), "h");
  EXPECT_EQ(h.at("input_sha256"), r.input_sha256);
  EXPECT_EQ(h.at("present"), true);
  EXPECT_EQ(h.at("begin_line"), 89);
  EXPECT_EQ(h.at("end_line"), 108);
  EXPECT_EQ(h.at("fields").begin().key(), "samples_written");
  EXPECT_EQ(h.at("fields").at("samples_written").at("value"), 802);
  EXPECT_EQ(h.at("fields").at("samples_written").at("line"), 90);
  EXPECT_EQ(h.at("fields").at("mag_not_ready").at("value"), 8);
  EXPECT_EQ(h.at("fields").at("gps_sentences_bad").at("value"), 1);
  EXPECT_EQ(h.at("fields").at("sample_service_max_us").at("value"), 3356);
  EXPECT_EQ(h.at("fields").at("sample_service_max_us").at("unit"), "us");
  EXPECT_EQ(h.at("fields").at("reset_cause").at("value"), 1);
  EXPECT_EQ(h.at("fields").size(), health_fields.size());
  const auto e = nlohmann::ordered_json::parse(events_json(r));
  EXPECT_EQ(e.at("section"), "e");
  EXPECT_EQ(e.at("present"), true);
  EXPECT_EQ(e.at("fields").at("event_counter").at("value"), 1);
  EXPECT_EQ(e.at("fields").at("table_slots").at("value"), 8);
  EXPECT_EQ(e.at("fields").at("copy_locked").at("value"), 0);
  ASSERT_EQ(e.at("records").size(), 1u);
  const auto& x = e.at("records").at(0);  // "0 1 1 1 344 0 3 802 601 010621 120007.00"
  EXPECT_EQ(x.at("slot"), 0);
  EXPECT_EQ(x.at("event_number"), 1);
  EXPECT_EQ(x.at("trigger_source"), 1);
  EXPECT_EQ(x.at("lock_reason"), 1);
  EXPECT_EQ(x.at("locked"), true);
  EXPECT_DOUBLE_EQ(x.at("delta_v_kmh").get<double>(), 34.4);
  EXPECT_EQ(x.at("peak_tilt_deg"), 0);
  EXPECT_EQ(x.at("accel_clipped_samples"), 3);
  EXPECT_EQ(x.at("samples_written"), 802);
  EXPECT_EQ(x.at("trigger_sample"), 601);
  EXPECT_EQ(x.at("date"), "010621");
  EXPECT_EQ(x.at("utc_time"), "120007.00");
  EXPECT_EQ(x.at("line"), 114);
}

TEST(Export, HealthAndEventsAbsentInAFormat1Dump) {
  const ParseResult r = parse_dump_file(bbx::parse::test::testdata("dump-full.txt"));
  const auto h = nlohmann::json::parse(health_json(r));
  EXPECT_EQ(h.at("present"), false);
  EXPECT_TRUE(h.at("fields").at("samples_written").is_null());
  const auto e = nlohmann::json::parse(events_json(r));
  EXPECT_EQ(e.at("present"), false);
  EXPECT_TRUE(e.at("records").empty());
}

TEST(Export, DeterministicBytes) {
  const ParseResult a = parse_dump_file(bbx::parse::test::testdata("dump-full.txt"));
  const ParseResult b = parse_dump_file(bbx::parse::test::testdata("dump-full.txt"));
  std::ostringstream ia, ib;
  write_imu_csv(ia, a);
  write_imu_csv(ib, b);
  EXPECT_EQ(ia.str(), ib.str());
  EXPECT_EQ(report_json(a, {}), report_json(b, {}));
}

}  // namespace
