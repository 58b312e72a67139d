#pragma once
// The strict decimal rule of the dump (docs/dump-format.md section 4), in ONE place: the plain rule
// `parse_decimal` and the 8-digits-at-a-time scanner `scan_decimal_fast` used by the hot m-record
// path. The fast scanner accepts a subset of what the plain rule accepts (at most 10 digits) and
// gives the same value; tests/parse/decimal_test.cpp checks it against the plain rule on a
// generated table and on every token of testdata/ and fuzz/corpus/. Internal, not installed.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>

#include <bbx/parse/grammar.hpp>

namespace bbx::parse::detail {

enum class NumStatus { ok, not_a_number, out_of_range };

/// Strict decimal: -?(0|[1-9][0-9]*), no "-0", at most 18 digits (larger is out_of_range).
[[nodiscard]] inline NumStatus parse_decimal(std::string_view s, std::int64_t& out) noexcept {
  std::size_t i = 0;
  bool neg = false;
  if (i < s.size() && s[i] == '-') {
    neg = true;
    ++i;
  }
  const std::size_t digits = s.size() - i;
  if (digits == 0) return NumStatus::not_a_number;
  if (s[i] == '0' && (digits > 1 || neg)) return NumStatus::not_a_number;
  std::int64_t v = 0;
  for (; i < s.size(); ++i) {
    const auto d = static_cast<unsigned>(static_cast<unsigned char>(s[i]) - '0');
    if (d > 9) return NumStatus::not_a_number;
    if (digits > 18) continue;  // keep scanning for non-digits, then report range
    v = v * 10 + static_cast<std::int64_t>(d);
  }
  if (digits > 18) return NumStatus::out_of_range;
  out = neg ? -v : v;
  return NumStatus::ok;
}

/// parse_decimal plus the range of a numeric FieldType.
[[nodiscard]] inline NumStatus parse_typed(std::string_view s, FieldType type,
                                           std::int64_t& out) noexcept {
  const NumStatus st = parse_decimal(s, out);
  if (st != NumStatus::ok) return st;
  const auto range = int_range(type);
  if (range && (out < range->min || out > range->max)) return NumStatus::out_of_range;
  return NumStatus::ok;
}

/// Leading decimal digits of the 8 bytes at c (SWAR: bytes minus '0', high bit set where a byte
/// is not 0..9). Returns how many (0..8) and their value. Needs 8 readable bytes at c.
[[nodiscard]] inline unsigned swar_leading_digits(const char* c, std::uint64_t& value) noexcept {
  std::uint64_t x = 0;
  std::memcpy(&x, c, 8);
  const std::uint64_t t = x - 0x3030303030303030ULL;
  const std::uint64_t bad = (t | (t + 0x7676767676767676ULL)) & 0x8080808080808080ULL;
  const unsigned n = bad == 0 ? 8u : static_cast<unsigned>(__builtin_ctzll(bad)) / 8u;
  if (n == 0) return 0;
  std::uint64_t v = t << (8u * (8u - n));  // right-align: missing leading digits become 0
  v = (v * 10u + (v >> 8u)) & 0x00FF00FF00FF00FFULL;
  v = (v * 100u + (v >> 16u)) & 0x0000FFFF0000FFFFULL;
  v = (v * 10000u + (v >> 32u)) & 0xFFFFFFFFULL;
  value = v;
  return n;
}

/// Fast path of the strict rule for one token starting at c and ending at the first byte that is
/// not a digit (or at e). Returns false when the token is not a strict decimal of at most 10
/// digits (the caller then explains it with parse_decimal); on true, c points past the digits and
/// out holds the value. `limit` >= e is the end of readable memory (SWAR loads stay below it).
[[nodiscard]] inline bool scan_decimal_fast(const char*& c, const char* e, const char* limit,
                                            std::int64_t& out) noexcept {
  const char* p = c;
  bool neg = false;
  if (p < e && *p == '-') {
    neg = true;
    ++p;
  }
  const char* const start = p;
  std::int64_t x = 0;
  std::uint64_t sw = 0;
  unsigned n = 0;
  if (limit - p >= 8 && (n = swar_leading_digits(p, sw)) < 8) {
    if (p + n > e) return false;  // digits run past the token end
    p += n;
    x = static_cast<std::int64_t>(sw);
  } else {
    while (p < e && static_cast<unsigned>(*p - '0') <= 9u) {
      if (p - start < 11) x = x * 10 + (*p - '0');  // longer is rejected below: no overflow
      ++p;
    }
  }
  const auto digits = p - start;
  if (digits == 0 || digits > 10 || (*start == '0' && (digits > 1 || neg))) return false;
  out = neg ? -x : x;
  c = p;
  return true;
}

}  // namespace bbx::parse::detail
