#pragma once
// Physical constants and unit factors shared by every library (docs/conventions.md, "Units and
// name suffixes"). pi comes from <numbers>; nothing here is hand-typed beyond the CGPM definition.
#include <numbers>

namespace bbx::imu {

/// Standard gravity g0 (CGPM 1901; the thesis's G_PADRAO). The unit of `_g`; local gravity is a
/// property of the Earth model, never of the unit conversion.
inline constexpr double standard_gravity_mps2 = 9.80665;
inline constexpr double rad_per_deg = std::numbers::pi / 180.0;
inline constexpr double deg_per_rad = 180.0 / std::numbers::pi;

}  // namespace bbx::imu
