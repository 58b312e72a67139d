#pragma once
// Monte-Carlo drives for the consistency check (acceptance 3): the random constants the navigator
// models are drawn from its own priors, once per drive, as the NEES test requires (Bar-Shalom,
// Li & Kirubarajan 2001, sec. 5.4.2: the truth's initial error must be a draw from P0; a
// simulator whose calibration is exact tests a filter against errors it says it may have but
// never gets, and its sigmas look too large).
#include <cstdint>
#include <string>

#include "sim_drive.hpp"

namespace navtest {

/// What was drawn (for printing; the drive and the parameters already hold it).
struct PriorDraw {
  Eigen::Vector3d gyro_bias_rads = Eigen::Vector3d::Zero();   ///< left by the calibration, sensor frame
  Eigen::Vector3d accel_bias_mps2 = Eigen::Vector3d::Zero();  ///< left by the calibration, sensor frame
  Eigen::Matrix3d gyro_scale_misalignment = Eigen::Matrix3d::Identity();  ///< the simulated gyro's
  double declination_error_deg = 0.0;  ///< reference declination minus the simulated field's
  double gps_fix_time_error_s = 0.0;   ///< added to every fix time
};

struct DrawnDrive {
  Drive drive;
  bbx::nav::NavParams params;  ///< the given ones, with the drawn declination as the reference
  PriorDraw draw;
};

/// Draws from `params` (deterministic in `seed`, which also seeds the simulator's noise):
/// - gyro bias and accelerometer offset left by the calibration: initial_gyro_bias_sigma_rads,
///   initial_accel_bias_sigma_mps2 per axis;
/// - the gyro's scale / cross-axis matrix I + N(0, gyro_scale_uncertainty^2) per element (the
///   calibration does not fit it);
/// - the reference declination's error: declination_sigma_deg;
/// - the fix-time error of the GPS records: gps_time_offset_sigma_s.
/// Everything else is the scenario's (the simulator's receiver keeps its 3.0 m vertical error,
/// 26 % over the navigator's VDOP 1.4 x UERE 1.7 m; docs/nav.md "Measured").
DrawnDrive simulate_drive_from_priors(const std::string& name, std::uint64_t seed, bbx::nav::NavParams params);

}  // namespace navtest
