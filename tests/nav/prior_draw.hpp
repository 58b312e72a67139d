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
  /// The given ones, with the drawn declination as the reference and the constraint and GPS white
  /// noise set to the truth's (simulate_drive_from_priors).
  bbx::nav::NavParams params;
  PriorDraw draw;
};

/// Draws from `params` (deterministic in `seed`, which also seeds the simulator's noise):
/// - gyro bias and accelerometer offset left by the calibration: initial_gyro_bias_sigma_rads,
///   initial_accel_bias_sigma_mps2 per axis;
/// - the gyro's scale / cross-axis matrix I + N(0, gyro_scale_uncertainty^2) per element (the
///   calibration does not fit it);
/// - the reference declination's error: declination_sigma_deg;
/// - the fix-time error of the GPS records: gps_time_offset_sigma_s.
/// The receiver's and the magnetometer's noise follow the navigator's noise model too:
/// - position error Gauss-Markov with sigma HDOP x gps_uere_m horizontally, VDOP x gps_uere_m
///   vertically, correlation time gps_error_correlation_s;
/// - Doppler velocity noise gps_velocity_sigma_mps per horizontal axis, the only speed and course
///   noise (along and across the track alike, as gps_velocity_sigma_mps and
///   gps_velocity_cross_sigma_mps by default);
/// - magnetometer white noise per sample that makes mag_heading_sigma_deg per block.
/// Two noises the simulator cannot draw from the model are set in the returned parameters to the
/// truth's instead: nhc_sigma_mps to the white-equivalent of the simulated car's lateral and
/// vertical body velocity (it has no side slip), gps_white_sigma_m to the NMEA altitude rounding.
/// Not in the model and left as simulated: the vibration (the navigator's accelerometer noise is
/// white, at its level on the rests).
/// Without the noise part the simulator's sensors are better than the model on most counts (exact
/// course, 0.27 deg of magnetometer noise per block against 3) and worse on one (vertical error
/// 3.0 m against VDOP 1.4 x UERE 1.7 = 2.4 m); docs/nav.md "Measured" gives both runs.
DrawnDrive simulate_drive_from_priors(const std::string& name, std::uint64_t seed, bbx::nav::NavParams params);

}  // namespace navtest
