// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The bbx-rig command line's timed inputs: "T:TEXT" (--serial, --bt; "\n" and "\r" are escapes)
// and "T:BUTTON[:HOLD]" (--key; BUTTON as button_from_name, HOLD in seconds, default 0.1).
#include <bbx/rig/rig_run.hpp>

#include <optional>
#include <string_view>

namespace bbx::rig {

[[nodiscard]] std::optional<SerialInput> parse_timed_text(std::string_view spec);
[[nodiscard]] std::optional<KeyPress> parse_key_press(std::string_view spec);

}  // namespace bbx::rig
