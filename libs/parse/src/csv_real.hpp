#pragma once
// The imu.csv number rule for real cells, in ONE place: what std::from_chars (general format)
// accepts, e.g. "-12.345", "1e-3", "0.5"; no sign '+', no blanks. One speed trick behind one
// seam: `csv_real` first tries the common shape -?[0-9]+(.[0-9]+)? with at most 15 significant
// digits and 22 decimals, where the value is the digits as an exact integer divided by an exact
// power of ten: one correctly rounded IEEE division gives the correctly rounded value, the same
// double from_chars gives (Clinger 1990, "How to read floating point numbers accurately", the
// fast path). Everything else goes to `csv_real_plain` (from_chars). tests/parse/csv_real_test.cpp
// checks the two against each other on generated tables, random cells and every real cell of
// testdata/ and fuzz/corpus/; the imu.csv fuzz target checks each cell it reads. Measured gain:
// bench/README.md "imu.csv numbers". Internal, not installed.
#include <charconv>
#include <cstdint>
#include <string_view>
#include <system_error>

namespace bbx::parse::detail {

/// from_chars over the whole cell: false if it is empty, not a number, or has trailing bytes.
[[nodiscard]] inline bool csv_real_plain(std::string_view s, double& out) noexcept {
  if (s.empty()) return false;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size();
}

/// The same result as csv_real_plain, faster on plain decimals.
[[nodiscard]] inline bool csv_real(std::string_view s, double& out) noexcept {
  static constexpr double pow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                     1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                     1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};  // all exact
  std::size_t i = s.size() > 0 && s[0] == '-' ? 1 : 0;
  const std::size_t int_begin = i;
  std::uint64_t digits = 0;
  int significant = 0;  // digits after the leading zeros
  for (; i < s.size(); ++i) {
    const unsigned d = static_cast<unsigned char>(s[i]) - unsigned{'0'};
    if (d > 9) break;
    digits = digits * 10 + d;
    significant += (significant > 0 || d != 0) ? 1 : 0;
    if (significant > 15) return csv_real_plain(s, out);
  }
  if (i == int_begin) return csv_real_plain(s, out);  // no integer digit (".5", "inf", "")
  std::size_t decimals = 0;
  if (i < s.size()) {
    if (s[i] != '.') return csv_real_plain(s, out);  // an exponent or not a number
    const std::size_t frac_begin = ++i;
    for (; i < s.size(); ++i) {
      const unsigned d = static_cast<unsigned char>(s[i]) - unsigned{'0'};
      if (d > 9) return csv_real_plain(s, out);
      digits = digits * 10 + d;
      significant += (significant > 0 || d != 0) ? 1 : 0;
      if (significant > 15) return csv_real_plain(s, out);
    }
    decimals = i - frac_begin;
    if (decimals == 0 || decimals > 22) return csv_real_plain(s, out);  // "5." and long tails
  }
  // digits < 10^15 < 2^53: exact as a double, as is 10^decimals; the quotient is rounded once.
  const double v = static_cast<double>(digits) / pow10[decimals];
  out = int_begin == 1 ? -v : v;
  return true;
}

}  // namespace bbx::parse::detail
