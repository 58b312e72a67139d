#pragma once
// Internal lexing helpers of the dump parser: line classification pieces, strict decimal numbers
// (docs/dump-format.md sections 1, 2, 4). Not installed, not part of the API.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <bbx/parse/crc16.hpp>
#include <bbx/parse/grammar.hpp>

namespace bbx::parse::detail {

/// True if every byte is printable ASCII 0x20-0x7E.
[[nodiscard]] inline bool all_printable(std::string_view s) noexcept {
  unsigned bad = 0;
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    bad |= static_cast<unsigned>(u < 0x20u) | static_cast<unsigned>(u > 0x7Eu);
  }
  return bad == 0;
}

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

enum class CrcStatus { ok, absent, malformed, mismatch };

struct CrcSplit {
  std::string_view payload;
  CrcStatus status = CrcStatus::absent;
  std::uint16_t declared = 0;
  std::uint16_t computed = 0;
};

[[nodiscard]] inline int hex_value(char c) noexcept {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

/// Split `<payload> *HHHH` and verify. A line with " *" but a bad suffix is malformed; a line
/// without any '*' has no checksum.
[[nodiscard]] inline CrcSplit split_checksum(std::string_view line) noexcept {
  CrcSplit r;
  r.payload = line;
  const std::size_t n = line.size();
  if (n >= 6 && line[n - 6] == ' ' && line[n - 5] == '*') {
    int v = 0;
    bool ok = true;
    for (std::size_t i = n - 4; i < n; ++i) {
      const int h = hex_value(line[i]);
      if (h < 0) ok = false;
      v = v * 16 + (h < 0 ? 0 : h);
    }
    if (ok) {
      r.payload = line.substr(0, n - 6);
      r.declared = static_cast<std::uint16_t>(v);
      r.computed = crc16(r.payload);
      r.status = r.declared == r.computed ? CrcStatus::ok : CrcStatus::mismatch;
      return r;
    }
  }
  if (line.find('*') != std::string_view::npos) r.status = CrcStatus::malformed;
  return r;
}

}  // namespace bbx::parse::detail
