// testdata/corrupt/: each damaged dump with the diagnostic it must produce (kind, severity, line),
// written by hand from how testdata/make_testdata.py damaged testdata/dump-small.txt (second m
// sample at line 22, m end line 25, g section lines 26-34).
#include <bbx/parse/dump.hpp>

#include <cstdio>
#include <string>

#include <bbx/parse/crc16.hpp>

#include <gtest/gtest.h>

#include "test_paths.hpp"

namespace {

using namespace bbx::parse;

struct Case {
  const char* file;
  DiagKind kind;
  Severity severity;
  std::size_t line;           // 0 = whole input
  const char* section;
  std::size_t m_samples;      // samples expected in the output
  bool is_dump;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.file; }

class Corrupt : public ::testing::TestWithParam<Case> {};

TEST_P(Corrupt, ReportsExpectedDiagnosticAndReconciles) {
  const Case& c = GetParam();
  const ParseResult r = parse_dump_file(bbx::parse::test::testdata(std::string("corrupt/") + c.file));
  bool found = false;
  for (const Diagnostic& d : r.diagnostics) {
    if (d.kind == c.kind && d.line == c.line && d.severity == c.severity && d.section == c.section) {
      found = true;
    }
  }
  std::string all;
  for (const Diagnostic& d : r.diagnostics) {
    all += std::to_string(d.line) + " " + std::string(to_string(d.kind)) + ": " + d.message + "\n";
  }
  EXPECT_TRUE(found) << "expected " << to_string(c.kind) << " at line " << c.line << "; got:\n"
                     << all;
  EXPECT_EQ(r.is_dump, c.is_dump);
  EXPECT_EQ(r.imu.samples.size(), c.m_samples);
  EXPECT_TRUE(bbx::parse::test::counts_reconcile(r));
  EXPECT_TRUE(bbx::parse::test::records_accounted(r));
  for (const Diagnostic& d : r.diagnostics) EXPECT_FALSE(d.message.empty());
}

constexpr Severity E = Severity::error;
constexpr Severity W = Severity::warning;

INSTANTIATE_TEST_SUITE_P(
    Testdata, Corrupt,
    ::testing::Values(
        Case{"truncated-mid-line.txt", DiagKind::field_count, E, 22, "m", 1, true},
        Case{"truncated-mid-line.txt", DiagKind::no_final_newline, W, 22, "m", 1, true},
        Case{"truncated-mid-section.txt", DiagKind::unclosed_section, E, 22, "m", 2, true},
        Case{"truncated-mid-section.txt", DiagKind::missing_samples, E, 22, "m", 2, true},
        Case{"missing-end-delimiter.txt", DiagKind::unclosed_section, E, 25, "m", 4, true},
        Case{"bad-checksum.txt", DiagKind::bad_checksum, E, 22, "m", 3, true},
        Case{"bad-checksum.txt", DiagKind::missing_samples, E, 22, "m", 3, true},
        Case{"wrong-count.txt", DiagKind::count_mismatch, E, 25, "m", 4, true},
        Case{"non-numeric-field.txt", DiagKind::not_a_number, E, 22, "m", 3, true},
        Case{"value-outside-int16.txt", DiagKind::out_of_range, E, 22, "m", 3, true},
        Case{"wrong-field-count.txt", DiagKind::field_count, E, 22, "m", 3, true},
        Case{"gps-wrong-field-count.txt", DiagKind::field_count, E, 32, "g", 4, true},
        Case{"binary-garbage.txt", DiagKind::binary_bytes, E, 23, "m", 4, true},
        Case{"binary-garbage.txt", DiagKind::count_mismatch, E, 27, "m", 4, true},
        Case{"empty.txt", DiagKind::not_a_dump, E, 0, "", 0, false},
        Case{"not-a-dump.txt", DiagKind::not_a_dump, E, 0, "", 0, false},
        Case{"duplicated-section.txt", DiagKind::duplicate_section, E, 35, "g", 4, true},
        Case{"console-interleaved.txt", DiagKind::field_count, E, 22, "m", 4, true},
        Case{"console-interleaved.txt", DiagKind::count_mismatch, E, 26, "m", 4, true},
        Case{"unknown-section.txt", DiagKind::unknown_section, W, 26, "x", 4, true},
        Case{"nul-bytes.txt", DiagKind::binary_bytes, E, 22, "m", 3, true},
        Case{"bad-version.txt", DiagKind::bad_version, E, 2, "", 4, true},
        Case{"no-end-marker.txt", DiagKind::no_end_marker, W, 0, "", 4, true},
        Case{"duplicate-line.txt", DiagKind::duplicate_sample, E, 23, "m", 4, true},
        Case{"duplicate-line.txt", DiagKind::count_mismatch, E, 26, "m", 4, true},
        Case{"address-mismatch.txt", DiagKind::address_mismatch, E, 22, "m", 3, true},
        Case{"no-checksum-line.txt", DiagKind::no_checksum, W, 22, "m", 4, true},
        Case{"line-too-long.txt", DiagKind::line_too_long, E, 22, "m", 3, true}),
    [](const ::testing::TestParamInfo<Case>& p) {
      std::string n = p.param.file;
      n = n.substr(0, n.find('.')) + "_" + std::string(to_string(p.param.kind));
      for (char& ch : n) {
        if (ch == '-') ch = '_';
      }
      return n;
    });

TEST(Corrupt, CrlfIsClean) {
  const ParseResult r = parse_dump_file(bbx::parse::test::testdata("corrupt/crlf.txt"));
  EXPECT_TRUE(r.diagnostics.empty());
  EXPECT_EQ(r.imu.samples.size(), 4u);
}

TEST(Corrupt, UnknownSectionLinesCounted) {
  const ParseResult r = parse_dump_file(bbx::parse::test::testdata("corrupt/unknown-section.txt"));
  EXPECT_EQ(r.counts.unknown, 1u);
  EXPECT_EQ(r.error_count(), 0u);
}

TEST(Corrupt, NoCheckSumLineFlagsSample) {
  const ParseResult r = parse_dump_file(bbx::parse::test::testdata("corrupt/no-checksum-line.txt"));
  ASSERT_EQ(r.imu.samples.size(), 4u);
  EXPECT_EQ(r.imu.samples[1].flags, static_cast<std::uint32_t>(bbx::imu::flag_no_checksum));
  EXPECT_EQ(r.imu.samples[0].flags, 0u);
}

TEST(Corrupt, GapFlagAfterRejectedSample) {
  const ParseResult r = parse_dump_file(bbx::parse::test::testdata("corrupt/bad-checksum.txt"));
  ASSERT_EQ(r.imu.samples.size(), 3u);
  EXPECT_EQ(r.imu.samples[1].index, 2u);
  EXPECT_TRUE(r.imu.samples[1].flags & bbx::imu::flag_index_gap);
  EXPECT_NEAR(r.imu.samples[1].t_s, 0.02, 1e-12);  // time from the address, not the line order
  EXPECT_EQ(r.imu.missing_samples, 1u);
}

}  // namespace

namespace {

// Builds a one-sample m section around `sample` (checksummed with the verified crc16).
std::string one_sample_dump(const std::string& sample) {
  std::string d = "#[bbx 1]#\n#[m\n";
  const auto rec = [&](const std::string& p) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "%04X", bbx::parse::crc16(p));
    d += p + " *" + buf + "\n";
  };
  for (const char* h :
       {"sample_period_us 10000", "smplrt_div 9", "gyro_dlpf_cfg 6", "accel_dlpf_cfg 6",
        "accel_fs_code 0", "gyro_fs_code 0", "mag_bits 16", "mag_mode 6", "asa_x 128",
        "asa_y 128", "asa_z 128", "record_bytes 18", "ring_start_address 0",
        "ring_end_address 1800000000", "first_address 0", "last_address 1799999982",
        "trigger_address -1"}) {
    rec(h);
  }
  rec(sample);
  d += "m]# 18\n";
  return d;
}

struct NumberCase {
  const char* sample;
  bool accepted;
  bbx::parse::DiagKind kind;  // when rejected
};

class SampleNumbers : public ::testing::TestWithParam<NumberCase> {};

TEST_P(SampleNumbers, StrictDecimalRules) {
  const NumberCase& c = GetParam();
  const auto r = bbx::parse::parse_dump(one_sample_dump(c.sample));
  EXPECT_EQ(r.counts.m.rejected, c.accepted ? 0u : 1u) << c.sample;
  if (!c.accepted) {
    EXPECT_TRUE(bbx::parse::test::has_diag(r, c.kind, 20)) << c.sample;
  }
}

using bbx::parse::DiagKind;
INSTANTIATE_TEST_SUITE_P(
    Edges, SampleNumbers,
    ::testing::Values(
        NumberCase{"0 0 -32768 32767 0 -1 1 -32768 32767 0 9", true, DiagKind::not_a_number},
        NumberCase{"99999999 1799999982 1 2 3 4 5 6 7 8 9", true, DiagKind::not_a_number},
        NumberCase{"0 0 -0 0 0 0 0 0 0 0 0", false, DiagKind::not_a_number},
        NumberCase{"0 0 007 0 0 0 0 0 0 0 0", false, DiagKind::not_a_number},
        NumberCase{"0 0 +7 0 0 0 0 0 0 0 0", false, DiagKind::not_a_number},
        NumberCase{"0 0 32768 0 0 0 0 0 0 0 0", false, DiagKind::out_of_range},
        NumberCase{"0 0 -32769 0 0 0 0 0 0 0 0", false, DiagKind::out_of_range},
        NumberCase{"0 0 12345678901 0 0 0 0 0 0 0 0", false, DiagKind::out_of_range},
        // found by the fuzzer (signed overflow in the digit loop before the fix)
        NumberCase{"2001111111111111111111 0 0 0 0 0 0 0 0 0 0", false, DiagKind::out_of_range},
        NumberCase{"0 0 1  0 0 0 0 0 0 0 0", false, DiagKind::field_count},
        NumberCase{"0 0 1 0 0 0 0 0 0 0 0 ", false, DiagKind::field_count},
        NumberCase{"0 0 0x10 0 0 0 0 0 0 0 0", false, DiagKind::not_a_number},
        NumberCase{"0 18 1 0 0 0 0 0 0 0 0", false, DiagKind::address_mismatch}));

}  // namespace
