// Line framing and structural-line recognition (docs/dump-format.md sections 1 and 3).
#include "framing.hpp"

#include <fmt/format.h>

namespace bbx::parse::detail {
namespace {

bool is_lower(char c) { return c >= 'a' && c <= 'z'; }

}  // namespace

LineKind classify(std::string_view t) noexcept {
  if (t.empty()) return LineKind::blank;
  if (t[0] != '#' && (t.size() < 3 || t[1] != ']')) return LineKind::other;  // fast: data lines
  if (t.size() >= 5 && t.substr(0, 5) == "#[bbx") return LineKind::version;
  if (t == "#[end]#") return LineKind::end_marker;
  if (t.size() == 3 && t[0] == '#' && t[1] == '[' && is_lower(t[2])) return LineKind::begin;
  if (t.size() >= 3 && is_lower(t[0]) && t[1] == ']' && t[2] == '#') return LineKind::end_line;
  return LineKind::other;
}

std::string describe_byte(std::string_view t) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    const auto u = static_cast<unsigned char>(t[i]);
    if (u < 0x20u || u > 0x7Eu) return fmt::format("byte 0x{:02X} at column {}", u, i + 1);
  }
  return "no bad byte";
}

}  // namespace bbx::parse::detail
