// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A device with its own clock (sample ticks, measurement ends). The board asks for the next
// instant something happens and advances the device to it; devices never see simavr.
#include <optional>

namespace bbx::rig {

class TimedDevice {
 public:
  virtual ~TimedDevice() = default;
  /// Simulated time of the next internal event, or nothing when idle.
  [[nodiscard]] virtual std::optional<double> next_event_s() const = 0;
  /// Process every internal event up to and including t_s.
  virtual void advance_to(double t_s) = 0;
};

}  // namespace bbx::rig
