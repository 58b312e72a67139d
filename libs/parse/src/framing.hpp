#pragma once
// Internal: line framing of a dump (docs/dump-format.md section 1): splitting the input into
// lines and telling structural lines from everything else. Not installed.
#include <cstddef>
#include <cstring>
#include <string>
#include <string_view>

#include "parse_state.hpp"

namespace bbx::parse::detail {

enum class LineKind { blank, version, begin, end_marker, end_line, other };

/// Kind of a line (terminator removed). Data lines are recognised by their first bytes only.
[[nodiscard]] LineKind classify(std::string_view line) noexcept;

/// If `line` (not itself structural) is one edit (insertion, deletion or substitution of one byte,
/// e.g. a flipped case or a trailing space) away from a structural line, that structural line's
/// form ("#[m", "m]# <count> *HHHH", "#[end]#", "#[bbx 1]#", "#[bbx 2]#"); else "".
[[nodiscard]] std::string near_structural(std::string_view line);

/// Reports `line` as damaged_structure (error) if near_structural finds a form; returns whether.
bool report_damaged_structure(std::string_view line, std::size_t line_no, std::string section,
                              Diags& diags);

/// Reads a version line (LineKind::version) into `format_version` (1 .. dump_format_latest);
/// a malformed or unsupported one is a bad_version error (docs/dump-format.md section 3).
void read_version_line(std::string_view line, std::size_t line_no, int& format_version,
                       Diags& diags);

/// Checks a console line (outside any section, before #[end]#): damaged structure, a valid record
/// checksum (record_outside_section, error), non-printable bytes (binary_bytes, warning).
void check_console_line(std::string_view line, std::size_t line_no, Diags& diags);

/// "byte 0xHH at column N" for the first non-printable byte, "no bad byte" if none.
[[nodiscard]] std::string describe_byte(std::string_view line);

/// Calls on_line(text, line_number, byte_offset) for every line: LF-terminated, a CR before the
/// LF removed, a last line without LF included. Returns the number of lines.
template <class F>
std::size_t for_each_line(std::string_view in, F&& on_line) {
  std::size_t pos = 0;
  std::size_t no = 0;
  while (pos < in.size()) {
    const void* nl = std::memchr(in.data() + pos, '\n', in.size() - pos);
    const std::size_t end =
        nl == nullptr ? in.size()
                      : static_cast<std::size_t>(static_cast<const char*>(nl) - in.data());
    std::string_view t = in.substr(pos, end - pos);
    if (!t.empty() && t.back() == '\r') t.remove_suffix(1);
    ++no;
    on_line(t, no, pos);
    pos = end + 1;
  }
  return no;
}

}  // namespace bbx::parse::detail
