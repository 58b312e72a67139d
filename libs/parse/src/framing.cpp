// Line framing and structural-line recognition (docs/dump-format.md sections 1 and 3).
#include "framing.hpp"

#include <algorithm>
#include <utility>

#include <fmt/format.h>

#include <bbx/parse/grammar.hpp>

#include "decimal.hpp"
#include "lex.hpp"

namespace bbx::parse::detail {
namespace {

bool is_lower(char c) { return c >= 'a' && c <= 'z'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_hex(char c) { return is_digit(c) || (c >= 'A' && c <= 'F') || (c >= 'a' && c <= 'f'); }

// Levenshtein distance of a and b is exactly 1.
bool one_edit(std::string_view a, std::string_view b) {
  if (a.size() > b.size()) std::swap(a, b);
  if (a == b || b.size() - a.size() > 1) return false;
  std::size_t i = 0;
  while (i < a.size() && a[i] == b[i]) ++i;
  return a.size() == b.size() ? a.substr(i + 1) == b.substr(i + 1) : a.substr(i) == b.substr(i + 1);
}

// What may follow `x]#` on an end line: nothing, " <count>" or " <count> *HHHH".
bool end_line_rest(std::string_view r) {
  if (r.empty()) return true;
  if (r[0] != ' ') return false;
  std::size_t i = 1;
  while (i < r.size() && is_digit(r[i])) ++i;
  if (i == 1) return false;
  if (i == r.size()) return true;
  return r.size() == i + 6 && r[i] == ' ' && r[i + 1] == '*' && is_hex(r[i + 2]) &&
         is_hex(r[i + 3]) && is_hex(r[i + 4]) && is_hex(r[i + 5]);
}

// One edit inside the `x]#` prefix of an end line (edits after it leave a line that classify()
// already calls an end line).
bool near_end_line(std::string_view t) {
  const auto at = [&](std::size_t i) { return i < t.size() ? t[i] : '\0'; };
  const auto rest = [&](std::size_t from) { return end_line_rest(t.substr(std::min(from, t.size()))); };
  const char c0 = at(0), c1 = at(1), c2 = at(2), c3 = at(3);
  return (c1 == ']' && c2 == '#' && !is_lower(c0) && rest(3)) ||     // letter replaced
         (is_lower(c0) && c1 != ']' && c2 == '#' && rest(3)) ||      // ']' replaced
         (is_lower(c0) && c1 == ']' && c2 != '#' && rest(3)) ||      // '#' replaced
         (c0 == ']' && c1 == '#' && rest(2)) ||                      // letter lost
         (is_lower(c0) && c1 == '#' && rest(2)) ||                   // ']' lost
         (is_lower(c0) && c1 == ']' && rest(2)) ||                   // '#' lost
         (is_lower(c1) && c2 == ']' && c3 == '#' && rest(4)) ||      // byte before the letter
         (is_lower(c0) && c2 == ']' && c3 == '#' && rest(4)) ||      // byte after the letter
         (is_lower(c0) && c1 == ']' && c3 == '#' && rest(4));        // byte inside "]#"
}

}  // namespace

std::string near_structural(std::string_view t) {
  // Every structural line is at most 20 bytes ("x]# 4294967295 *HHHH") and starts with one of
  // "#[" or "x]#": a one-edit neighbour is at most 21 bytes with '#', '[' or ']' in its first 4.
  if (t.empty() || t.size() > 21 || t.substr(0, 4).find_first_of("#[]") == std::string_view::npos) {
    return {};
  }
  if (one_edit(t, "#[end]#")) return "#[end]#";
  for (int v = dump_format_version; v <= dump_format_latest; ++v) {  // every defined format
    const std::string version = fmt::format("#[bbx {}]#", v);
    if (one_edit(t, version)) return version;
  }
  for (char c = 'a'; c <= 'z'; ++c) {
    const char begin[3] = {'#', '[', c};
    if (one_edit(t, std::string_view(begin, 3))) return std::string(begin, 3);
  }
  if (near_end_line(t)) return "x]# <count> *HHHH";
  return {};
}

LineKind classify(std::string_view t) noexcept {
  if (t.empty()) return LineKind::blank;
  if (t[0] != '#' && (t.size() < 3 || t[1] != ']')) return LineKind::other;  // fast: data lines
  if (t.size() >= 5 && t.substr(0, 5) == "#[bbx") return LineKind::version;
  if (t == "#[end]#") return LineKind::end_marker;
  if (t.size() == 3 && t[0] == '#' && t[1] == '[' && is_lower(t[2])) return LineKind::begin;
  if (t.size() >= 3 && is_lower(t[0]) && t[1] == ']' && t[2] == '#') return LineKind::end_line;
  return LineKind::other;
}

bool report_damaged_structure(std::string_view t, std::size_t no, std::string section,
                              Diags& diags) {
  const std::string form = near_structural(t);
  if (form.empty()) return false;
  diags.add(Severity::error, DiagKind::damaged_structure, no, std::move(section), "",
            fmt::format("'{}' is one byte edit away from the structural line '{}': damaged "
                        "structure (the line is not used)",
                        t, form));
  return true;
}

void read_version_line(std::string_view t, std::size_t no, int& format_version, Diags& diags) {
  std::int64_t v = 0;
  const bool shaped = t.size() > 8 && t.substr(0, 6) == "#[bbx " && t.substr(t.size() - 2) == "]#";
  if (!shaped || parse_decimal(t.substr(6, t.size() - 8), v) != NumStatus::ok) {
    diags.add(Severity::error, DiagKind::bad_version, no, "", "",
              fmt::format("malformed version line (expected '#[bbx N]#', N {} to {}); parsed as "
                          "version {}",
                          dump_format_version, dump_format_latest, dump_format_version));
    return;
  }
  if (v < dump_format_version || v > dump_format_latest) {
    diags.add(Severity::error, DiagKind::bad_version, no, "", "",
              fmt::format("unsupported format version {}; parsed as version {}", v,
                          dump_format_version));
    format_version = v > 0 && v < 1000000 ? static_cast<int>(v) : -1;
    return;
  }
  format_version = static_cast<int>(v);
}

void check_console_line(std::string_view t, std::size_t no, Diags& diags) {
  if (report_damaged_structure(t, no, "", diags)) return;
  if (split_checksum(t).status == CrcStatus::ok) {
    diags.add(Severity::error, DiagKind::record_outside_section, no, "", "",
              "a line with a valid record checksum outside any section: its section's begin "
              "line is missing or damaged (the line is not used)");
    return;
  }
  if (!all_printable(t)) {
    diags.add(Severity::warning, DiagKind::binary_bytes, no, "", "",
              fmt::format("console text with non-printable bytes ({})", describe_byte(t)));
  }
}

std::string describe_byte(std::string_view t) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    const auto u = static_cast<unsigned char>(t[i]);
    if (u < 0x20u || u > 0x7Eu) return fmt::format("byte 0x{:02X} at column {}", u, i + 1);
  }
  return "no bad byte";
}

}  // namespace bbx::parse::detail
