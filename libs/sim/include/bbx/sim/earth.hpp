#pragma once
// Earth model of the simulator: local gravity and the geomagnetic field in NED
// (docs/scenarios.md "earth"; frames in docs/conventions.md).
#include <Eigen/Core>

namespace bbx::sim {

struct EarthParams {
  /// Local gravity magnitude. Default: the thesis's Brasilia value G_BSB (Defs.h, CF_* record).
  double gravity_mps2 = 9.7808439;
  /// Geomagnetic total intensity F. Default: Brasilia, approximate IGRF/WMM value for epoch
  /// 2021.0 (docs/scenarios.md "Earth defaults" gives the sources and their uncertainty).
  double field_total_uT = 23.1;
  /// Inclination (dip), positive down (Brasilia is slightly negative: the field points up).
  double inclination_deg = -9.5;
  /// Declination, positive east of geographic north (Brasilia ~ -21.8 deg in 2021).
  double declination_deg = -21.8;

  /// Gravitational acceleration vector in NED (+down), m/s^2.
  [[nodiscard]] Eigen::Vector3d gravity_ned_mps2() const;
  /// Field vector in NED: F * [cos I cos D, cos I sin D, sin I].
  [[nodiscard]] Eigen::Vector3d field_ned_uT() const;
};

}  // namespace bbx::sim
