// The 8-digits-at-a-time fast path (scan_decimal_fast, imu_fields_fast) against the plain strict
// decimal rule (parse_decimal, parse_typed): on a generated table of tokens and on every line of
// every dump in testdata/ and fuzz/corpus/. The fast path may decline (the checked path then
// decides) but must never accept what the plain rule rejects or give another value, and must take
// every well-formed sample line.
#include <array>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "decimal.hpp"
#include "lex.hpp"
#include "section_decoders.hpp"
#include "test_paths.hpp"

namespace bbx::parse::detail {
namespace {

// Length of the leading digit run after an optional '-'.
std::size_t token_end(std::string_view s) {
  std::size_t i = !s.empty() && s[0] == '-' ? 1 : 0;
  while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
  return i;
}

// Checks one token text followed by `after` (bytes the SWAR load may see beyond the token).
void check_token(const std::string& token, const std::string& after) {
  const std::string buf = token + after;
  for (const bool padded : {false, true}) {
    const char* c = buf.data();
    const char* const e = buf.data() + token.size();
    const char* const limit = padded ? buf.data() + buf.size() : e;
    std::int64_t fast = 0;
    const bool took = scan_decimal_fast(c, e, limit, fast);
    const std::string_view run = std::string_view(token).substr(0, token_end(token));
    std::int64_t plain = 0;
    const bool plain_ok = parse_decimal(run, plain) == NumStatus::ok;
    if (took) {
      ASSERT_TRUE(plain_ok) << "fast accepted '" << token << "'";
      ASSERT_EQ(fast, plain) << token;
      ASSERT_EQ(static_cast<std::size_t>(c - buf.data()), run.size()) << token;
    }
    const std::size_t digits = run.size() - (run.starts_with('-') ? 1 : 0);
    const bool next_is_digit = !after.empty() && after[0] >= '0' && after[0] <= '9';
    if (plain_ok && digits <= 10 && run.size() == token.size() && !(padded && next_is_digit)) {
      ASSERT_TRUE(took) << "fast declined strict decimal '" << token << "'";
    }
  }
}

TEST(Decimal, FastScannerAgreesWithThePlainRuleOnAGeneratedTable) {
  std::vector<std::string> tokens;
  // Every string of up to 5 bytes over an alphabet that covers signs, zeros, digits, separators.
  const std::string alphabet = "-0159 a*";
  std::vector<std::string> level{""};
  for (int len = 1; len <= 5; ++len) {
    std::vector<std::string> next;
    for (const std::string& s : level) {
      for (const char ch : alphabet) next.push_back(s + ch);
    }
    tokens.insert(tokens.end(), next.begin(), next.end());
    level = std::move(next);
  }
  // Edges of the record types and of the SWAR word, leading zeros, long runs.
  for (const char* t : {"0", "-0", "00", "-00", "7", "-32768", "32767", "-32769", "32768",
                        "4294967295", "4294967296", "12345678", "123456789", "1234567890",
                        "12345678901", "-1234567890", "99999999", "100000000", "000000001",
                        "999999999999999999", "1000000000000000000", "-"}) {
    tokens.emplace_back(t);
  }
  std::mt19937_64 rng(20261216);
  for (int i = 0; i < 20000; ++i) {
    std::string t = (rng() % 3 == 0) ? "-" : "";
    const int n = 1 + static_cast<int>(rng() % 20);
    for (int k = 0; k < n; ++k) t.push_back(static_cast<char>('0' + rng() % 10));
    if (rng() % 8 == 0) t[rng() % t.size()] = static_cast<char>(rng() % 256);
    tokens.push_back(std::move(t));
  }
  for (const std::string& t : tokens) {
    for (const char* after : {"", " ", " 123456789", "9", "\n", "*0000000"}) {
      check_token(t, after);
      if (HasFatalFailure()) return;
    }
  }
}

// Plain reference for one m record payload: exactly 11 single-space separated strict decimals
// within their grammar types.
bool plain_record(std::string_view p, std::array<std::int64_t, imu_fields>& v) {
  std::size_t start = 0;
  for (std::size_t k = 0; k < imu_fields; ++k) {
    const std::size_t sp = k + 1 < imu_fields ? p.find(' ', start) : p.size();
    if (sp == std::string_view::npos) return false;
    if (parse_typed(p.substr(start, sp - start), imu_record_fields[k].type, v[k]) != NumStatus::ok) {
      return false;
    }
    start = sp + 1;
  }
  return true;
}

TEST(Decimal, FastRecordPathAgreesWithThePlainRuleOnEveryCorpusLine) {
  std::vector<std::filesystem::path> files;
  for (const char* dir : {"testdata", "fuzz/corpus"}) {
    for (const auto& e : std::filesystem::recursive_directory_iterator(test::source_dir() / dir)) {
      if (e.is_regular_file()) files.push_back(e.path());
    }
  }
  ASSERT_GT(files.size(), 10u);
  std::size_t lines = 0;
  std::size_t taken = 0;
  for (const auto& f : files) {
    const std::string bytes = test::read(f);
    std::size_t pos = 0;
    while (pos < bytes.size()) {
      std::size_t nl = bytes.find('\n', pos);
      if (nl == std::string::npos) nl = bytes.size();
      std::string_view line(bytes.data() + pos, nl - pos);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      pos = nl + 1;
      ++lines;
      const std::string_view payload = split_checksum(line).payload;
      for (const bool whole_input : {true, false}) {
        // limit: the end of the whole file (as the parser passes it) or the payload end.
        const char* limit = whole_input ? bytes.data() + bytes.size() : payload.data() + payload.size();
        std::array<std::int64_t, imu_fields> fast{};
        std::array<std::int64_t, imu_fields> plain{};
        const bool f_ok = imu_fields_fast(payload, limit, fast);
        const bool p_ok = plain_record(payload, plain);
        ASSERT_EQ(f_ok, p_ok) << f << ": '" << payload << "'";
        if (f_ok) {
          ASSERT_EQ(fast, plain) << f << ": '" << payload << "'";
          taken += whole_input ? 1 : 0;
        }
      }
    }
  }
  EXPECT_GT(taken, 1000u) << "the corpus holds sample lines";
  EXPECT_GT(lines, taken);
}

}  // namespace
}  // namespace bbx::parse::detail
