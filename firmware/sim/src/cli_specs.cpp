// SPDX-License-Identifier: GPL-3.0-or-later
#include <bbx/rig/cli_specs.hpp>

#include <cmath>
#include <string>

namespace bbx::rig {
namespace {

std::optional<double> number(std::string_view s) {
  try {
    std::size_t used = 0;
    const std::string str(s);
    const double v = std::stod(str, &used);
    if (used != str.size() || !std::isfinite(v) || v < 0.0) return std::nullopt;
    return v;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace

std::optional<SerialInput> parse_timed_text(std::string_view spec) {
  const auto colon = spec.find(':');
  if (colon == std::string_view::npos) return std::nullopt;
  const auto t = number(spec.substr(0, colon));
  if (!t) return std::nullopt;
  SerialInput in;
  in.t_s = *t;
  for (std::size_t i = colon + 1; i < spec.size(); ++i) {
    if (spec[i] == '\\' && i + 1 < spec.size() && (spec[i + 1] == 'n' || spec[i + 1] == 'r')) {
      in.text.push_back(spec[i + 1] == 'n' ? '\n' : '\r');
      ++i;
    } else {
      in.text.push_back(spec[i]);
    }
  }
  return in;
}

std::optional<KeyPress> parse_key_press(std::string_view spec) {
  const auto c1 = spec.find(':');
  if (c1 == std::string_view::npos) return std::nullopt;
  const auto t = number(spec.substr(0, c1));
  if (!t) return std::nullopt;
  const auto rest = spec.substr(c1 + 1);
  const auto c2 = rest.find(':');
  const auto b = button_from_name(rest.substr(0, c2));
  if (!b || *b == Button::none) return std::nullopt;
  KeyPress k;
  k.t_s = *t;
  k.button = *b;
  if (c2 != std::string_view::npos) {
    const auto h = number(rest.substr(c2 + 1));
    if (!h || *h <= 0.0) return std::nullopt;
    k.hold_s = *h;
  }
  return k;
}

}  // namespace bbx::rig
