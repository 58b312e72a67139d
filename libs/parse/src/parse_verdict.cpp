// The end of a parse: is the input a dump at all, did it end with its marker, and the
// diagnostics in line order (docs/dump-format.md sections 3 and 8).
#include <algorithm>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "section_logs.hpp"

namespace bbx::parse::detail {

void finish_parse(ParseResult& r, Diags& diags, const InputFrame& frame) {
  cross_checks(r, diags);
  r.is_dump = frame.version_seen || frame.any_section;
  if (!r.is_dump) {
    diags.add(Severity::error, DiagKind::not_a_dump, 0, "", "",
              frame.bytes == 0 ? std::string("empty input: not a dump")
                               : fmt::format("no version line and no section in {} line(s), {} byte(s): "
                                             "not a dump",
                                             frame.lines, frame.bytes));
  } else if (!frame.end_seen) {
    diags.add(Severity::warning, DiagKind::no_end_marker, 0, "", "",
              "no end-of-dump marker #[end]#: the dump may be truncated");
  }
  r.version_line_seen = frame.version_seen;
  r.end_marker_seen = frame.end_seen;
  diags.finish();
  std::stable_sort(r.diagnostics.begin(), r.diagnostics.end(), [](const Diagnostic& a, const Diagnostic& b) {
    constexpr std::size_t last = std::numeric_limits<std::size_t>::max();
    return (a.line == 0 ? last : a.line) < (b.line == 0 ? last : b.line);
  });
}

}  // namespace bbx::parse::detail
