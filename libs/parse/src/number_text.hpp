#pragma once
// Internal seam for the output writers' number text: exactly the text of fmt's `{:.9g}` and
// `{:.6f}` (the plain formatters below, the reference the tests compare against), computed with
// integer arithmetic instead of fmt's general algorithm.
// - put_g9: |v| = m * 2^e exactly; the 9 significant digits are m * 10^k / 2^-e rounded half to
//   even on the exact 128-bit remainder (no floating-point step, so no double rounding). Fast
//   path for 1e-11 <= |v| < 1e9 (every SI value of a dump); anything else goes to fmt.
// - put_fixed6: t_s = n * 1e-6 for an integer n (the time base is whole microseconds); printed
//   from n when the double is exactly the one nearest n / 1e6, else by fmt.
// Writers format into a char buffer (`char* put_x(char* p, ...)` returns the new end) with room
// for the longest text of the call (max_g9_chars, max_fixed6_chars, max_int_chars).
// Measured gain: bench/README.md. Tests: tests/parse/imu_csv_test.cpp.
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include <fmt/format.h>

namespace bbx::parse::detail {

inline constexpr std::size_t max_g9_chars = 16;      ///< "-1.23456789e-308"
inline constexpr std::size_t max_fixed6_chars = 317; ///< '-', 309 integer digits, '.', 6 decimals
inline constexpr std::size_t max_int_chars = 20;     ///< 64-bit integers
/// Bytes a put_g9 / put_int call may write at p (text plus fixed-size copies past its end).
inline constexpr std::size_t scratch_chars = 24;

inline char* put_g9_plain(char* p, double v) { return fmt::format_to(p, "{:.9g}", v); }
inline char* put_fixed6_plain(char* p, double v) { return fmt::format_to(p, "{:.6f}", v); }

namespace g9 {

__extension__ typedef unsigned __int128 u128;  // GCC/Clang extension: exact 128-bit products

inline constexpr std::array<std::uint64_t, 20> pow10 = [] {
  std::array<std::uint64_t, 20> t{};
  std::uint64_t x = 1;
  for (auto& e : t) {
    e = x;
    x *= 10;
  }
  return t;
}();

inline constexpr std::array<char, 200> digit_pairs = [] {
  std::array<char, 200> t{};
  for (std::size_t i = 0; i < 100; ++i) {
    t[2 * i] = static_cast<char>('0' + i / 10);
    t[2 * i + 1] = static_cast<char>('0' + i % 10);
  }
  return t;
}();

/// The 8 decimal digits of n < 10^8, zero padded.
inline void eight_digits(char* out, std::uint32_t n) {
  const std::uint32_t hi = n / 10000, lo = n % 10000;
  const std::uint32_t parts[4] = {hi / 100, hi % 100, lo / 100, lo % 100};
  for (std::size_t i = 0; i < 4; ++i) std::memcpy(out + 2 * i, &digit_pairs[2 * parts[i]], 2);
}

/// The double nearest 10^(i - 12), i = 0 .. 21 (1 / 10^n is correctly rounded: 10^n is exact).
inline constexpr std::array<double, 22> pow10_double = [] {
  std::array<double, 22> t{};
  for (std::size_t i = 0; i < t.size(); ++i) {
    const int n = static_cast<int>(i) - 12;
    t[i] = n >= 0 ? static_cast<double>(pow10[static_cast<std::size_t>(n)])
                  : 1.0 / static_cast<double>(pow10[static_cast<std::size_t>(-n)]);
  }
  return t;
}();

inline constexpr std::size_t digits_room = 24;  ///< digit buffers: fixed 8-byte reads stay inside

/// How many of the 8 digit characters at d end in '0' (d[7] is the last digit).
inline int trailing_zero_digits(const char* d) {
  std::uint64_t w = 0;
  std::memcpy(&w, d, 8);
  w ^= 0x3030303030303030ULL;  // '0' bytes become 0
  if (w == 0) return 8;
  // The last digit is the highest byte in memory order: little-endian -> leading zero bytes.
  if constexpr (std::endian::native == std::endian::little) return std::countl_zero(w) / 8;
  return std::countr_zero(w) / 8;
}

/// floor(m * 10^k / 2^s) and whether the exact quotient's discarded part rounds it up (half to
/// even). Needs m < 2^53, k <= 19, 1 <= s <= 127.
struct Scaled {
  std::uint64_t q;
  bool up;
};
inline Scaled scale(std::uint64_t m, int k, int s) {
  const u128 n = static_cast<u128>(m) * pow10[static_cast<std::size_t>(k)];
  const u128 one = 1;
  const u128 rem = n & ((one << s) - 1);
  const u128 half = one << (s - 1);
  const u128 q = n >> s;
  if (q >> 64 != 0) return {~std::uint64_t{0}, false};  // cannot be 9 digits: caller re-scales
  const auto q64 = static_cast<std::uint64_t>(q);
  return {q64, rem > half || (rem == half && (q64 & 1U) != 0)};
}

}  // namespace g9

/// fmt `{:.9g}` of v, exactly (C printf `%.9g`: style f for decimal exponents -4 .. 8, else e;
/// trailing zeros and a bare decimal point removed). Writes up to scratch_chars bytes at p.
inline char* put_g9(char* p, double v) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof v);
  const bool negative = (bits >> 63) != 0;
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  if (biased == 0 && (bits << 1) == 0) {  // +-0: "0" / "-0"
    if (negative) *p++ = '-';
    *p++ = '0';
    return p;
  }
  if (biased == 0 || biased == 0x7ff) return put_g9_plain(p, v);  // subnormal, inf, nan
  const std::uint64_t m = (bits & ((std::uint64_t{1} << 52) - 1)) | (std::uint64_t{1} << 52);
  const int e = biased - 1075;  // |v| = m * 2^e, 2^52 <= m < 2^53
  // Decimal exponent x = floor(log10 |v|): |v| is in [2^(e+52), 2^(e+53)), so x is
  // floor((e + 52) log10 2) (78913 / 2^18: exact for |e + 52| < 1650) or one more, which a
  // compare with the double nearest 10^(x+1) decides (the integer check below keeps it exact
  // when |v| is that double).
  int x = ((e + 52) * 78913) >> 18;
  if (x < -11 || x > 8) return put_g9_plain(p, v);
  x += std::fabs(v) >= g9::pow10_double[static_cast<std::size_t>(x + 12)] ? 1 : 0;
  if (x > 8) return put_g9_plain(p, v);
  g9::Scaled d = g9::scale(m, 8 - x, -e);  // e < 0 here: |v| < 1e9 < 2^52
  if (d.q < 100000000u) {                  // |v| is the double just below 10^(x)
    if (x == -11) return put_g9_plain(p, v);
    --x;
    d = g9::scale(m, 8 - x, -e);
  }
  if (d.q < 100000000u || d.q >= 1000000000u) return put_g9_plain(p, v);
  auto n = static_cast<std::uint32_t>(d.q + (d.up ? 1U : 0U));  // 9 digits, or 10^9 after rounding
  if (n == 1000000000u) {  // rounded up to the next power of ten
    if (x == 8) return put_g9_plain(p, v);  // 1e+09: style e with a positive exponent
    n = 100000000u;
    ++x;
  }
  // The 9 digits, then fixed-size copies and an advance by the real length (no variable copies).
  char digits[g9::digits_room] = {};
  digits[0] = static_cast<char>('0' + n / 100000000u);
  g9::eight_digits(digits + 1, n % 100000000u);
  const int last = 8 - g9::trailing_zero_digits(digits + 1);  // index of the last digit kept
  *p = '-';
  p += negative ? 1 : 0;
  if (x >= 0) {  // style f, x + 1 integer digits: d..d[.d..d]
    std::memcpy(p, digits, 9);
    std::memcpy(p + x + 2, digits + x + 1, 8);
    p[x + 1] = '.';
    return p + (last > x ? last + 2 : x + 1);
  }
  if (x >= -4) {  // style f: 0.[000]d..d
    std::memcpy(p, "0.000000", 8);
    std::memcpy(p + 1 - x, digits, 9);
    return p + 1 - x + last + 1;
  }
  p[0] = digits[0];  // style e: d[.d..d]e-XX
  p[1] = '.';
  std::memcpy(p + 2, digits + 1, 8);
  p += last > 0 ? last + 2 : 1;
  std::memcpy(p, "e-", 2);
  std::memcpy(p + 2, &g9::digit_pairs[2 * static_cast<std::size_t>(-x)], 2);
  return p + 4;
}

inline char* put_fixed6(char* p, double v) {
  if (std::isfinite(v) && std::fabs(v) < 1e9 && !(v == 0.0 && std::signbit(v))) {
    const auto n = static_cast<std::int64_t>(std::llround(v * 1e6));
    if (static_cast<double>(n) / 1e6 == v) {
      // v is the double nearest n / 1e6, and |v - n/1e6| < 0.5e-6: {:.6f} prints n / 1e6.
      const std::uint64_t a = n < 0 ? static_cast<std::uint64_t>(-n) : static_cast<std::uint64_t>(n);
      if (n < 0) *p++ = '-';
      p = std::to_chars(p, p + max_int_chars, a / 1000000u).ptr;
      *p++ = '.';
      std::uint64_t frac = a % 1000000u;
      for (int i = 5; i >= 0; --i) {
        p[i] = static_cast<char>('0' + frac % 10u);
        frac /= 10u;
      }
      return p + 6;
    }
  }
  return put_fixed6_plain(p, v);
}

/// Decimal integer (std::to_chars text). Below 10^8 in magnitude: 8 digits at once, leading
/// zeros skipped by a fixed copy (writes up to scratch_chars bytes at p).
template <class Int>
inline char* put_int(char* p, Int v) {
  if constexpr (std::endian::native == std::endian::little) {
    std::uint64_t a = 0;
    bool negative = false;
    if constexpr (std::is_signed_v<Int>) {
      negative = v < 0;
      a = negative ? 0 - static_cast<std::uint64_t>(v) : static_cast<std::uint64_t>(v);
    } else {
      a = v;
    }
    if (a < 100000000u) {
      *p = '-';
      p += negative ? 1 : 0;
      char d[g9::digits_room] = {};
      g9::eight_digits(d, static_cast<std::uint32_t>(a));
      std::uint64_t w = 0;
      std::memcpy(&w, d, 8);
      w ^= 0x3030303030303030ULL;  // first digit at the lowest address: trailing zero bytes
      const int skip = w == 0 ? 7 : std::countr_zero(w) / 8;
      std::memcpy(p, d + skip, 8);
      return p + 8 - skip;
    }
  }
  return std::to_chars(p, p + max_int_chars, v).ptr;
}

}  // namespace bbx::parse::detail
