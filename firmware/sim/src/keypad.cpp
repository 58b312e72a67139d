// SPDX-License-Identifier: GPL-3.0-or-later
#include <bbx/rig/keypad.hpp>

namespace bbx::rig {

std::optional<Button> button_from_name(std::string_view name) {
  if (name == "select" || name == "centre" || name == "center") return Button::select;
  if (name == "up") return Button::up;
  if (name == "down") return Button::down;
  if (name == "left") return Button::left;
  if (name == "right") return Button::right;
  if (name == "none") return Button::none;
  return std::nullopt;
}

const char* to_string(Button b) {
  switch (b) {
    case Button::select: return "select";
    case Button::up: return "up";
    case Button::down: return "down";
    case Button::left: return "left";
    case Button::right: return "right";
    case Button::none: return "none";
  }
  return "none";
}

}  // namespace bbx::rig
