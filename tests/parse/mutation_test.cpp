// Acceptance 4: deleting, duplicating or altering any single record line is reported with its
// line number and the counts reconcile. Exhaustive over every record line of two dumps.
#include <bbx/parse/dump.hpp>

#include <cctype>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "test_paths.hpp"

namespace {

using namespace bbx::parse;
using bbx::parse::test::counts_reconcile;
using bbx::parse::test::has_diag;
using bbx::parse::test::records_accounted;

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

// Record lines: inside a section, not its begin or end line.
std::vector<std::size_t> record_lines(const std::vector<std::string>& lines) {
  std::vector<std::size_t> out;
  bool in = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (l.size() == 3 && l[0] == '#' && l[1] == '[') {
      in = true;
    } else if (l.size() >= 3 && l[1] == ']' && l[2] == '#') {
      in = false;
    } else if (in) {
      out.push_back(i);
    }
  }
  return out;
}

bool has_error_at(const ParseResult& r, std::size_t line) {
  for (const auto& d : r.diagnostics) {
    if (d.severity == Severity::error && d.line == line) return true;
  }
  return false;
}

class Mutation : public ::testing::TestWithParam<const char*> {};

TEST_P(Mutation, DeleteDuplicateAlterEveryRecordLine) {
  const auto lines = split_lines(bbx::parse::test::read(bbx::parse::test::testdata(GetParam())));
  const ParseResult clean = parse_dump(join(lines));
  ASSERT_EQ(clean.error_count(), 0u);
  const auto recs = record_lines(lines);
  ASSERT_GT(recs.size(), 20u);
  for (const std::size_t i : recs) {
    const std::size_t no = i + 1;  // 1-based line of the mutated record
    SCOPED_TRACE("line " + std::to_string(no) + ": " + lines[i]);
    {  // delete: the section count no longer matches; the loss is named where it is detected
      auto m = lines;
      m.erase(m.begin() + static_cast<std::ptrdiff_t>(i));
      const ParseResult r = parse_dump(join(m));
      EXPECT_TRUE(has_diag(r, DiagKind::count_mismatch));
      const bool data_record = lines[i][0] >= '0' && lines[i][0] <= '9';
      if (data_record) {
        // The next line now has number `no`: missing_samples is reported there (next sample or
        // the end line for the last one).
        EXPECT_TRUE(has_diag(r, DiagKind::missing_samples, no));
      } else {
        EXPECT_TRUE(has_diag(r, DiagKind::missing_field));
      }
      EXPECT_TRUE(counts_reconcile(r));
      EXPECT_TRUE(records_accounted(r));
      EXPECT_EQ(r.counts.total_lines, lines.size() - 1);
    }
    {  // duplicate: the copy (line no + 1) is rejected
      auto m = lines;
      m.insert(m.begin() + static_cast<std::ptrdiff_t>(i), lines[i]);
      const ParseResult r = parse_dump(join(m));
      EXPECT_TRUE(has_error_at(r, no + 1));
      EXPECT_TRUE(has_diag(r, DiagKind::duplicate_field, no + 1) ||
                  has_diag(r, DiagKind::duplicate_sample, no + 1));
      EXPECT_TRUE(has_diag(r, DiagKind::count_mismatch));
      EXPECT_TRUE(counts_reconcile(r));
      EXPECT_TRUE(records_accounted(r));
      EXPECT_EQ(clean.counts.m.rejected + clean.counts.g.rejected + clean.counts.f.rejected +
                    clean.counts.l.rejected + 1,
                r.counts.m.rejected + r.counts.g.rejected + r.counts.f.rejected +
                    r.counts.l.rejected);
    }
    {  // alter one digit of the payload: the checksum catches it on that line
      auto m = lines;
      const std::size_t at = m[i].find_first_of("0123456789");
      ASSERT_NE(at, std::string::npos);
      m[i][at] = m[i][at] == '9' ? '0' : static_cast<char>(m[i][at] + 1);
      const ParseResult r = parse_dump(join(m));
      EXPECT_TRUE(has_diag(r, DiagKind::bad_checksum, no));
      EXPECT_TRUE(counts_reconcile(r));
      EXPECT_TRUE(records_accounted(r));
    }
  }
}

// Every single-bit flip of every byte of a structural line (version, begin, end, end marker) is an
// error somewhere (docs/dump-format.md section 3.1): the dump's structure carries no checksum, so a
// flip must never pass as console text or as an unknown section (`#[m` -> `#[i`, `#[l` -> `#[h`...).
TEST_P(Mutation, EveryBitFlipOfAStructuralLineIsAnError) {
  const auto lines = split_lines(bbx::parse::test::read(bbx::parse::test::testdata(GetParam())));
  std::size_t flips = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    const bool structural = l.starts_with("#[") || (l.size() >= 3 && l[1] == ']' && l[2] == '#');
    if (!structural) continue;
    for (std::size_t at = 0; at < l.size(); ++at) {
      for (int bit = 0; bit < 8; ++bit) {
        auto m = lines;
        m[i][at] = static_cast<char>(static_cast<unsigned char>(l[at]) ^ (1u << bit));
        const char c = m[i][at];
        // A hex letter of the end line's checksum in the other case is the same line (section 2).
        const bool crc_case = at + 4 >= l.size() && l.find(" *") != std::string::npos &&
                              bit == 5 && std::isxdigit(static_cast<unsigned char>(c)) != 0;
        if (crc_case) continue;
        const ParseResult r = parse_dump(join(m));
        ++flips;
        EXPECT_GT(r.error_count(), 0u) << "line " << i + 1 << " '" << l << "' -> '" << m[i] << "'";
      }
    }
  }
  EXPECT_GT(flips, 100u);
}

INSTANTIATE_TEST_SUITE_P(Testdata, Mutation,
                         ::testing::Values("dump-small.txt", "dump-full.txt"),
                         [](const ::testing::TestParamInfo<const char*>& p) {
                           return p.index == 0 ? std::string("small") : std::string("full");
                         });

}  // namespace
