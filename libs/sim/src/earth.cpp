#include <bbx/sim/earth.hpp>

#include <cmath>

#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>

namespace bbx::sim {

Eigen::Vector3d EarthParams::gravity_ned_mps2() const { return {0.0, 0.0, gravity_mps2}; }

Eigen::Vector3d EarthParams::field_ned_uT() const {
  const double inc = inclination_deg * bbx::imu::rad_per_deg;
  const double dec = declination_deg * bbx::imu::rad_per_deg;
  return field_total_uT *
         Eigen::Vector3d(std::cos(inc) * std::cos(dec), std::cos(inc) * std::sin(dec), std::sin(inc));
}

}  // namespace bbx::sim
