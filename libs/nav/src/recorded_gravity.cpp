#include <bbx/nav/recorded_gravity.hpp>

#include <exception>
#include <string>

namespace bbx::nav {

std::optional<double> recorded_gravity_mps2(const parse::ParseResult& dump) {
  const auto text = dump.factory.text("gravity_local_text");
  if (!text) return std::nullopt;
  try {
    const double g = std::stod(*text);
    if (g > 9.7 && g < 9.9) return g;
  } catch (const std::exception&) {  // not a number: as absent
  }
  return std::nullopt;
}

}  // namespace bbx::nav
