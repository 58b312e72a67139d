#pragma once
// What every tool that reads a dump tells its user about the dump's damage (issue 9: nothing is lost
// without an error): one warning per kind of loss, printed on stderr and recorded in the tool's
// output (sidecar, report), so a damaged dump is never used silently. bbx-parse itself lists every
// diagnostic instead.
#include <string>
#include <string_view>
#include <vector>

#include <bbx/parse/dump.hpp>

namespace bbx::parse {

/// Empty for an undamaged dump; else e.g. "the dump has 2 parse errors (bbx-parse lists them);
/// used the 801 accepted samples", "1 of 802 recorded samples are missing from the dump", "the
/// dump's ring buffer could not be unrolled: samples are in address order". `used` says what the
/// tool did with the accepted samples ("used", "fused"...).
[[nodiscard]] std::vector<std::string> damage_warnings(const ParseResult& r,
                                                       std::string_view used = "used");

}  // namespace bbx::parse
