#pragma once
// Vehicle state at any time from a navigation result, for the crash-event analysis (speed at
// time zero, the pre-crash table). Reads NavResult::smoothed; no I/O.
#include <optional>
#include <vector>

#include <bbx/nav/navigate.hpp>

namespace bbx::nav {

/// One row of a pre-crash table: vehicle frame (SAE: x forward, y right), true north.
struct VehicleState {
  double t_s = 0.0;
  double speed_kmh = 0.0, speed_sigma_kmh = 0.0;
  /// Kinematic acceleration along body x (longitudinal) and y (lateral, + right): f + R' g.
  double accel_long_mps2 = 0.0, accel_lat_mps2 = 0.0;
  double accel_long_sigma_mps2 = 0.0, accel_lat_sigma_mps2 = 0.0;
  double yaw_rate_dps = 0.0;  ///< heading rate, + clockwise seen from above
  double heading_deg = 0.0, heading_sigma_deg = 0.0;
  double roll_deg = 0.0, roll_sigma_deg = 0.0;
  double pitch_deg = 0.0, pitch_sigma_deg = 0.0;
  bool clipped = false;  ///< the nearest sample was clipped (accelerations unreliable)
  /// Source label for reports: "GPS-aided inertial (RTS smoothed)".
  const char* source = "GPS-aided inertial (RTS smoothed)";
};

/// State at t_s: the nearest smoothed sample (within half a sample period), else nullopt
/// (t_s outside the recording).
[[nodiscard]] std::optional<VehicleState> state_at(const NavResult& result, double t_s);

/// Rows at t_zero_s + from_s, ... step 1/rate_hz ..., up to t_zero_s + to_s (inclusive); rows
/// outside the recording are left out (the caller reports the gap).
[[nodiscard]] std::vector<VehicleState> state_table(const NavResult& result, double t_zero_s,
                                                    double from_s, double to_s, double rate_hz);

}  // namespace bbx::nav
