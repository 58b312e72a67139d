#pragma once
// The local gravity a dump's factory record carries (`gravity_local_text`, measured at the
// factory calibration), as navigation uses it: accepted only within 9.7..9.9 m/s^2 (Earth's
// surface range); otherwise absent and the WGS-84 normal gravity is used (docs/nav.md).
#include <optional>

#include <bbx/parse/dump.hpp>

namespace bbx::nav {

[[nodiscard]] std::optional<double> recorded_gravity_mps2(const parse::ParseResult& dump);

}  // namespace bbx::nav
