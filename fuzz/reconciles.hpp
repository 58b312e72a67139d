#pragma once
// The line accounting of docs/dump-format.md section 8, checked by the dump fuzz targets: every
// line is counted exactly once, and a section's lines are its accepted plus its rejected ones.
#include <bbx/parse/dump.hpp>

#include <cstddef>

namespace bbx::fuzz {

inline bool reconciles(const bbx::parse::ParseResult& r) {
  std::size_t sum = r.counts.structural + r.counts.console + r.counts.unknown;
  for (const auto s : bbx::parse::all_sections) {
    const auto& c = r.counts.of(s);
    if (c.lines != c.accepted + c.rejected) return false;
    sum += c.lines + c.blank;
  }
  return sum == r.counts.total_lines;
}

}  // namespace bbx::fuzz
