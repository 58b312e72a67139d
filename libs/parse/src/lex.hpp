#pragma once
// Internal lexing helpers of the dump parser: printable bytes and the record checksum suffix
// (docs/dump-format.md sections 1, 2). Numbers: decimal.hpp. Not installed, not part of the API.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <bbx/parse/crc16.hpp>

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
