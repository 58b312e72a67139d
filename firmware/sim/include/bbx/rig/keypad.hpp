// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The analog keypad on A0: one resistor ladder, one voltage per button (HARDWARE.md).
#include <optional>
#include <string_view>

namespace bbx::rig {

enum class Button { none, select, up, down, left, right };

/// Voltage on A0 with this button held, in millivolts.
[[nodiscard]] constexpr int keypad_mv(Button b) {
  switch (b) {
    case Button::none: return 5000;
    case Button::select: return 0;
    case Button::up: return 700;
    case Button::down: return 1600;
    case Button::left: return 2500;
    case Button::right: return 3300;
  }
  return 5000;
}

/// "select" (also "centre"/"center"), "up", "down", "left", "right", "none".
[[nodiscard]] std::optional<Button> button_from_name(std::string_view name);
[[nodiscard]] const char* to_string(Button b);

}  // namespace bbx::rig
