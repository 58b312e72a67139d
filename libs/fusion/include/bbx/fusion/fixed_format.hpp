#pragma once
// Exact fixed-point decimal formatting of a double, correctly rounded (ties to even), the same
// text fmt's "{:.Nf}" gives (tests/fusion/fixed_format_test.cpp checks that on millions of
// values), but several times faster: the orientation CSV prints nine numbers per sample.
#include <string>

#include <fmt/format.h>

namespace bbx::fusion {

/// Appends `value` with `decimals` digits after the point (0..15). Values whose magnitude is
/// 1e17 / 10^decimals or more, and non-finite values, are handed to fmt.
void append_fixed(fmt::memory_buffer& out, double value, int decimals);

}  // namespace bbx::fusion
