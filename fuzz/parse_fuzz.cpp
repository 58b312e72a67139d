// libFuzzer harness for the dump reader (parse_dump): no input may crash, leak, hang, trip a
// sanitizer or break the line accounting (docs/dump-format.md section 8); every diagnostic names a
// line of the input and says something. The writers of bbx-parse's outputs run on the parse
// result in bbx_parse_outputs_fuzz (parse_outputs_fuzz.cpp): their fixed cost per call would hold
// this target far below its 2,000 exec/s (fuzz/README.md).
#include <bbx/parse/dump.hpp>

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "reconciles.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const bbx::parse::ParseResult r = bbx::parse::parse_dump(bytes);
  if (!bbx::fuzz::reconciles(r)) __builtin_trap();
  for (const auto& d : r.diagnostics) {
    if (d.line > r.counts.total_lines || d.message.empty()) __builtin_trap();
  }
  return 0;
}
