#pragma once
// Earth model of the simulator: local gravity and the geomagnetic field in NED
// (docs/scenarios.md "earth"; frames in docs/conventions.md).
#include <Eigen/Core>

namespace bbx::sim {

struct EarthParams {
  /// Local gravity magnitude. Default: the thesis's Brasilia value G_BSB (Defs.h, CF_* record).
  double gravity_mps2 = 9.7808439;
  /// Geomagnetic total intensity F. Default: Brasilia, epoch 2021.5 (IGRF-13 gives 23.47 uT;
  /// docs/scenarios.md "earth" gives the sources and their uncertainty).
  double field_total_uT = 23.1;
  /// Inclination (dip), positive down. Default: Brasilia, IGRF-13 at 2021.5 (the field points up
  /// out of the ground there, south of the magnetic equator).
  double inclination_deg = -28.8;
  /// Declination, positive east of geographic north (Brasilia ~ -21.8 deg in 2021).
  double declination_deg = -21.8;

  /// Gravitational acceleration vector in NED (+down), m/s^2.
  [[nodiscard]] Eigen::Vector3d gravity_ned_mps2() const;
  /// Field vector in NED: F * [cos I cos D, cos I sin D, sin I].
  [[nodiscard]] Eigen::Vector3d field_ned_uT() const;
};

}  // namespace bbx::sim
