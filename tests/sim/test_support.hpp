#pragma once
// Shared helpers of the sim tests (independent of the code under test).
#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <bbx/sim/scenario_json.hpp>

namespace bbx::sim::test {

inline constexpr double kDeg = std::numbers::pi / 180.0;

/// Angle between two attitudes, degrees.
inline double angle_deg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b) / kDeg;
}

inline double wrap_deg(double a) {
  while (a > 180.0) a -= 360.0;
  while (a <= -180.0) a += 360.0;
  return a;
}

inline Scenario bundled(const std::string& name) {
  return load_scenario_file(std::string(BBX_SCENARIO_DIR) + "/" + name + ".json");
}

}  // namespace bbx::sim::test
