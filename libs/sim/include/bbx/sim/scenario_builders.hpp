#pragma once
// Scenarios built in code for calibration/fusion tests (docs/scenarios.md "Building scenarios in
// code"). Each returns a complete Scenario with default errors; change .errors/.sensor afterwards.
#include <cstdint>

#include <bbx/sim/scenario.hpp>

namespace bbx::sim {

/// Static device, level (MPU z up) for n_samples ticks at the given FS codes (plus 1 s settle).
[[nodiscard]] Scenario static_capture(int n_samples, int accel_fs_code, int gyro_fs_code,
                                      double heading_deg = 0.0);
/// Six-point accelerometer poses x_up, x_down, y_up, y_down, z_up, z_down, each hold_s long after a
/// transition_s slew, with a select-button event button_delay_s into each hold.
[[nodiscard]] Scenario six_point_poses(int accel_fs_code, double hold_s = 8.0,
                                       double transition_s = 3.0, double button_delay_s = 1.0);
/// M static orientations spread over the sphere (Fibonacci points for the up axis), hold_s each.
[[nodiscard]] Scenario multi_pose_static(int poses, int accel_fs_code, double hold_s = 3.0);
/// Magnetometer tumble: tilt_max 180 = full sphere, 60 = 60-degree cap; n_samples ticks.
[[nodiscard]] Scenario mag_tumble(int n_samples, double tilt_max_deg = 180.0,
                                  double spin_rate_dps = 90.0);
/// Car-like capture: drive with turns covering all headings, roll/pitch within a few degrees.
[[nodiscard]] Scenario car_like(double duration_s, double max_slope_deg = 3.0,
                                std::uint64_t motion_seed = 3);
/// Thesis Simulation 1: W, N, E, W, N, W for 20 s each (heading -90/0/90/-90/0/-90).
[[nodiscard]] Scenario thesis_simulation_1();
/// Thesis Simulation 2: 20 s rotate, 20 s north, 20 s rotate, 20 s north, 5 s rotate, 5 s north.
[[nodiscard]] Scenario thesis_simulation_2();

}  // namespace bbx::sim
