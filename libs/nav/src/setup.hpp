#pragma once
#include <optional>
#include <string>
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

/// Throws std::invalid_argument for bad input (navigate.hpp).
[[nodiscard]] Setup prepare(const NavInput& input, const NavParams& params);
/// Gyro and accel read at t + delay (imu_delay.hpp), by linear interpolation between samples.
void compensate_filter_delay(Prepared& p, const ImuFilterDelay& delay);
/// White-noise densities from the rests (sensor_time_noise.cpp); sets p's densities and returns the
/// source text.
std::string measure_noise(Prepared& p, const NavParams& params);
/// Initial attitude (accel tilt + mag or GPS-course heading), velocity, position and P0 (init.cpp).
void initial_state(Setup& s, const NavParams& params);

}  // namespace bbx::nav::detail
