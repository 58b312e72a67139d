// The imu.csv real-number fast path (csv_real) against its plain reference (csv_real_plain, i.e.
// std::from_chars): the same acceptance and the same double, bit for bit, on a table of shapes at
// and beyond the fast path's limits, on random decimals and printed doubles, and on every
// comma-separated cell of the CSV files in testdata/ and fuzz/corpus/.
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "csv_real.hpp"
#include "test_paths.hpp"

namespace bbx::parse::detail {
namespace {

// Returns true when the fast path accepted the cell (so a caller can count what it covered).
bool expect_same(const std::string& cell) {
  double fast = 1.5, plain = 1.5;
  const bool f_ok = csv_real(cell, fast);
  const bool p_ok = csv_real_plain(cell, plain);
  EXPECT_EQ(f_ok, p_ok) << "'" << cell << "'";
  if (f_ok && p_ok) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(fast), std::bit_cast<std::uint64_t>(plain)) << "'" << cell << "'";
  }
  return f_ok;
}

TEST(CsvReal, ShapesAtAndBeyondTheFastPathLimits) {
  for (const char* cell :
       {"0", "-0", "0.0", "-0.0", "00012", "-00012.500", "1", "12.345", "-9.80665", "0.000001",
        "999999999999999", "9999999999999999", "0.999999999999999", "0.9999999999999999",
        "123456789012345.0", "1234567890123456.0", "0.0000000000000000000001",
        "0.00000000000000000000001", "1.0000000000000000000000", "4503599627370497.5",
        "9007199254740993", "0.1", "0.3", "2.675", "1e5", "1E-3", "-1.5e+2", "1.5e", ".5", "5.",
        "-", "", "+1", "--1", "1.2.3", "1,2", " 1", "1 ", "inf", "-inf", "nan", "infinity",
        "1e400", "-1e-400", "0x1p3", "1..2", "0.5x", "\x80", "12345678901234567890123"}) {
    (void)expect_same(cell);
  }
}

TEST(CsvReal, RandomDecimalsAndPrintedDoubles) {
  std::mt19937_64 rng(20261216);
  std::size_t fast = 0;
  char text[64];
  for (int n = 0; n < 150000; ++n) {
    std::string cell = (rng() % 2) ? "-" : "";
    const int int_digits = 1 + static_cast<int>(rng() % 18), frac_digits = static_cast<int>(rng() % 26);
    for (int d = 0; d < int_digits; ++d) cell += static_cast<char>('0' + (d == 0 && rng() % 3 ? 0 : rng() % 10));
    if (frac_digits > 0) {
      cell += '.';
      for (int d = 0; d < frac_digits; ++d) cell += static_cast<char>('0' + rng() % 10);
    }
    fast += expect_same(cell) ? 1u : 0u;
    // A random finite double as the writers print it: fixed, %.9g, %.17g.
    const double v = std::bit_cast<double>(rng());
    if (!std::isfinite(v)) continue;
    for (const char* fmt : {"%.6f", "%.9g", "%.17g"}) {
      std::snprintf(text, sizeof text, fmt, v);
      fast += expect_same(text) ? 1u : 0u;
    }
    std::snprintf(text, sizeof text, "%.*f", static_cast<int>(rng() % 12), std::ldexp(static_cast<double>(rng() % 2000000) - 1e6, -static_cast<int>(rng() % 20)));
    fast += expect_same(text) ? 1u : 0u;
  }
  EXPECT_GT(fast, 150000u) << "the fast path was exercised";
}

TEST(CsvReal, EveryCellOfTheCsvCorpus) {
  std::size_t cells = 0, files = 0;
  for (const char* dir : {"testdata", "fuzz/corpus"}) {
    for (const auto& e : std::filesystem::recursive_directory_iterator(test::source_dir() / dir)) {
      if (!e.is_regular_file() || e.path().extension() != ".csv") continue;
      ++files;
      const std::string bytes = test::read(e.path());
      std::string cell;
      for (const char ch : bytes) {
        if (ch == ',' || ch == '\n' || ch == '\r') {
          (void)expect_same(cell);
          ++cells;
          cell.clear();
        } else {
          cell += ch;
        }
      }
    }
  }
  EXPECT_GT(files, 10u);
  EXPECT_GT(cells, 100000u);
}

}  // namespace
}  // namespace bbx::parse::detail
