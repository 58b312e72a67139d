#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <bbx/nav/geomagnetic.hpp>
#include <bbx/nav/navigate.hpp>
#include <bbx/nav/wgs84.hpp>

#include "prepared.hpp"

namespace bbx::nav::detail {

struct Setup {
  Prepared prepared;
  std::optional<LocalFrame> frame;
  double gravity_mps2 = 0.0;
  std::string gravity_source;
  std::optional<GeomagneticField> field;
  double declination_deg = 0.0;
  std::string declination_source;
  double gps_rate_hz = 0.0;
  std::size_t clipped_samples = 0, pulse_samples = 0;
  ImuFilterDelay imu_delay;
  std::string noise_source;
  std::vector<std::string> warnings;
};

/// init.cpp's warning when x0 has no heading; carry_back_course_heading withdraws it.
inline constexpr std::string_view kUnknownInitialHeading =
    "initial heading unknown (no usable magnetometer or GPS course): large initial error";

/// Throws std::invalid_argument for bad input (navigate.hpp).
[[nodiscard]] Setup prepare(const NavInput& input, const NavParams& params);
/// Gyro and accel read at t + delay (imu_delay.hpp), by linear interpolation between samples.
void compensate_filter_delay(Prepared& p, const ImuFilterDelay& delay);
/// White-noise densities from the rests (sensor_time_noise.cpp); sets p's densities and returns the
/// source text.
std::string measure_noise(Prepared& p, const NavParams& params);
/// Initial attitude (accel tilt + mag or GPS-course heading), velocity, position and P0 (init.cpp).
void initial_state(Setup& s, const NavParams& params);
/// Without a magnetometer heading at the start, the first GPS-course alignment's heading as x0's
/// (heading_carry_back.cpp): runs one forward pass to find it.
void carry_back_course_heading(Setup& s, const NavParams& params);

}  // namespace bbx::nav::detail
