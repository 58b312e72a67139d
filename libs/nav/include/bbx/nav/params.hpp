#pragma once
// Parameters of the GNSS-aided inertial smoother (docs/nav.md "Parameters" gives each one's
// source). Units in the names; ranges are checked by validate().
#include <optional>
#include <string>
#include <vector>

namespace bbx::nav {

struct NavParams {
  /// IMU samples per covariance step and measurement epoch (1..50). 10 at 100 Hz = 10 Hz: the
  /// nominal state still integrates every sample; only P, the updates and the smoother run slower.
  int block_samples = 10;

  // IMU noise (continuous-time densities) and bias random walks.
  /// Fallbacks when the dump has no usable rest (noise_from_rests) or when that is off.
  double gyro_noise_rads_rthz = 3.5e-4;       ///< 2x MPU-9250 Table 1 (0.01 dps/rtHz); 1e-6..1e-1
  double accel_noise_mps2_rthz = 0.03;        ///< white specific-force noise incl. vibration; 1e-5..1
  /// Measure the gyro and accelerometer white-noise densities on the dump's rests (Allan
  /// deviation at one block, docs/nav.md "Noise from the data") instead of the two above.
  bool noise_from_rests = true;
  double noise_min_rest_s = 3.0;              ///< rest time needed for that (s, 0.5..600)
  double gyro_bias_walk_rads_rts = 2e-5;      ///< gyro bias random walk; 0..1e-2
  double accel_bias_walk_mps2_rts = 2e-4;     ///< accel bias random walk; 0..1
  /// Relative uncertainty of the gyro scale factor / cross-axis terms (not calibrated: bbx::calib
  /// fits the bias only), 0..0.1: the initial sigma of the yaw-rate column (state gyro_kz); the
  /// other two columns are process noise on the attitude, k^2 ((S + r)^2 - S^2) per block for a
  /// roll/pitch rotation r after a rotation S that still counts (next).
  double gyro_scale_uncertainty = 0.01;
  /// The roll/pitch columns' attitude error k x rotation is one error for a whole manoeuvre, not a
  /// fresh one per block: S above is the roll/pitch rotation so far, decayed with this time
  /// constant (s, 0.1..3600). Per block alone (k r)^2 summed 30 blocks of an 8 deg pitch-up to 1/30
  /// of (k x 8 deg)^2. 10 s: a manoeuvre's length (30 s gave the same NEES within 0.06).
  double gyro_scale_coherence_s = 10.0;
  bool earth_rotation = true;                 ///< gyros sense the Earth rate (a simulator may not)
  /// Also fill NavResult::forward (the filter alone, per sample, for comparisons; 0.4 kB per
  /// sample). Off: only NavResult::smoothed, which is what bbx-nav and bbx-event use.
  bool forward_samples = false;

  // Initial uncertainty (1 sigma).
  double initial_tilt_sigma_deg = 1.0;  ///< beyond the part explained by the accel bias
  double initial_heading_sigma_deg = 15.0;
  double initial_velocity_sigma_mps = 1.0;
  double initial_gyro_bias_sigma_rads = 5e-3;  ///< residual after calibration (0.3 dps)
  double initial_accel_bias_sigma_mps2 = 0.1;  ///< residual after calibration
  double init_window_s = 0.5;                  ///< accel/mag averaging for the initial attitude

  // GPS (NMEA as the firmware stores it: RMC position/speed/course of the epoch).
  /// Override of the parser's fix time: fix = record stamp - this (s, 0..1; docs/nav.md). Unset:
  /// the parser's fix_t_s (PPS, sentence stamps or the format-1 rule).
  std::optional<double> gps_latency_s;
  /// 1-sigma of the fix-time error (s, 1e-4..0.5): the state gps_time_offset, a random constant,
  /// starts with it. Default: the format-1 rule's spread measured on the rig
  /// (bbx::parse::format1_record_fix_delay_sigma_s, 0.11-0.14 s against the rule's 0.125 s). A
  /// fixed-time error turns the velocity vector in a turn: 5 ms at 0.8 rad/s is 0.23 deg of course.
  double gps_time_offset_sigma_s = 0.015;
  double gps_uere_m = 1.7;              ///< horizontal sigma = HDOP x this; vertical = VDOP x this
  double gps_min_position_sigma_m = 1.0;
  /// The receiver's position error is time-correlated (atmosphere, ephemeris, multipath): it is a
  /// first-order Gauss-Markov state with this correlation time (s, 0..3600) and steady-state sigma
  /// median(HDOP or VDOP) x gps_uere_m. 0 = white (every fix independent, sigma HDOP x UERE):
  /// a correlated error then passes for IMU information and the sigmas are too small.
  double gps_error_correlation_s = 30.0;
  /// Uncorrelated part of each fix's position error per axis with the Gauss-Markov model (m).
  double gps_white_sigma_m = 0.3;
  /// GPS velocity noise along the track (the speed's) and across it (speed x the course's), m/s,
  /// 1e-3..10. A Doppler velocity has the same noise on both; a receiver that smooths the course
  /// (or the simulator, whose course is exact) does not.
  double gps_velocity_sigma_mps = 0.15;
  double gps_velocity_cross_sigma_mps = 0.15;
  int gps_min_satellites = 4;
  double gps_max_hdop = 10.0;
  double gps_gate_chi2 = 25.0;          ///< reject innovations above this Mahalanobis^2
  /// Divergence reset: after this many consecutive valid fixes whose horizontal position failed the
  /// gate (0 = never; 0..100), the filter, not the receiver, is taken to be wrong: attitude,
  /// velocity, position and accelerometer bias get back a wide uncertainty (tilt
  /// `gps_reset_tilt_sigma_deg`, heading initial_heading_sigma_deg, velocity and position the
  /// epoch's innovations) and that epoch's GPS is applied ungated. Reported in the counts
  /// ("gps_divergence_reset") and the warnings with its time. Without it a filter that went wrong
  /// (a smooth launch taken for rest) rejects every later fix and its sigmas stay small.
  int gps_reset_rejections = 3;
  double gps_reset_tilt_sigma_deg = 10.0;  ///< 0.1..90
  /// Firmware 1 stores the RMC of epoch k with the GGA (altitude) of epoch k-1: altitude lag, s.
  double gps_altitude_lag_s = 1.0;
  /// Heading from the GPS course until an absolute heading was measured (no magnetometer, or none
  /// accepted yet), and later whenever the heading sigma exceeds `course_align_heading_sigma_deg`:
  /// when the car rolls above `course_align_min_speed_mps`, turning slower than
  /// `course_align_max_yaw_rate_rads`, the course is a heading measurement of sigma
  /// hypot(`course_align_sigma_deg` (side slip), gps_velocity_sigma_mps / speed), ungated; the
  /// non-holonomic constraint waits for a first absolute heading. Without it a heading
  /// tens of degrees off makes the constraint and GPS updates fail their gates, and the filter
  /// settles on the wrong heading with a small sigma.
  double course_align_heading_sigma_deg = 10.0;
  double course_align_min_speed_mps = 3.0;
  double course_align_sigma_deg = 3.0;
  double course_align_max_yaw_rate_rads = 0.1;

  // Magnetometer heading.
  bool use_magnetometer = true;
  double mag_heading_sigma_deg = 3.0;       ///< per block, covers residual soft/hard iron
  double mag_field_tolerance = 0.12;        ///< reject if | |m|/F - 1 | exceeds this
  double mag_dip_tolerance_deg = 6.0;       ///< reject if |dip - I| exceeds this
  /// Declination override (deg, east positive); unset = IGRF-13 at the first fix and date.
  std::optional<double> declination_deg;
  /// 1-sigma error of that declination (deg, 0.01..20): the state mag_azimuth_bias, a random
  /// constant, starts with it. A global model omits the crustal field, which bends the local
  /// declination by tenths of a degree (docs/nav.md "State"); treated as exact, a constant offset of
  /// the magnetometer heading leaked into roll and pitch once the heading noise was small.
  double declination_sigma_deg = 0.5;

  // Rest: zero velocity (ZUPT) and zero angular rate (ZARU).
  double rest_gyro_rads = 0.02;          ///< max |bias-corrected rate| of every sample in the block
  double rest_accel_std_mps2 = 0.08;     ///< max std of |f| over the block
  /// Rest also needs the estimated speed below this or below 3 sigma of the velocity, and no
  /// valid GPS fix within 1 s reporting a speed above it (a smooth road at constant speed, or a
  /// smooth launch without vibration, looks like rest to the IMU alone); m/s.
  double rest_max_speed_mps = 1.0;
  /// Rest also needs the block's mean specific force, rotated to NED with the estimated attitude,
  /// to have a horizontal part below this plus g x 3 x the tilt sigma (m/s^2, 0..10): a steady
  /// acceleration without rotation is not a rest even where no GPS can say so (a smooth launch
  /// in a GPS loss). 0.1 = the accelerometer-bias prior (initial_accel_bias_sigma_mps2).
  double rest_max_horizontal_accel_mps2 = 0.1;
  double zupt_sigma_mps = 0.02;
  double zaru_sigma_rads = 1e-3;

  // Non-holonomic constraint: no lateral / vertical body velocity while rolling.
  double nhc_min_speed_mps = 1.5;
  double nhc_sigma_mps = 0.15;
  double nhc_max_lateral_accel_mps2 = 7.0;  ///< above: possible skid, constraint off
  double nhc_max_yaw_rate_rads = 1.2;       ///< above: spin, constraint off

  // Crash pulses and clipping.
  double clip_fraction = 0.97;            ///< |raw| >= this x 32767 on any axis: clipped sample
  double pulse_accel_mps2 = 29.4;         ///< |f| above (3 g): a pulse sample
  double pulse_hold_s = 1.0;              ///< NHC / ZUPT / mag off this long after a pulse sample
  double clipped_velocity_sigma_mps = 5.0;  ///< velocity noise added per clipped sample (beyond-range force unknown)

  // Measurement noises from the data (docs/nav.md "Measurement noise from the innovations"):
  // forward passes before the smoother, each rescaling the noise sigma of GPS position (the white
  // part), GPS altitude, GPS velocity, the non-holonomic constraint and the magnetometer heading
  // by sqrt(mean normalized innovation squared / dof) of its accepted updates, clamped to the
  // type's [min, max] below. The *_sigma_* parameters above are the priors of the first pass.
  /// At most this many forward passes rescale (0 = the priors; 0..8); they stop early once no
  /// sigma moves by more than noise_adapt_tolerance (relative, 0.001..1). Off by default: on the
  /// simulated drives the estimated noises match the simulator's, but the attitude covariance
  /// then understates the errors (NEES 1.2-9.6, docs/nav.md "Measured"): the priors' margin
  /// covers errors the model does not have yet.
  int noise_adapt_passes = 0;
  double noise_adapt_tolerance = 0.05;
  int noise_adapt_min_updates = 30;      ///< fewer accepted updates of a type: its prior stays (1..1e6)
  double gps_white_sigma_min_m = 0.05;   ///< bounds of the adapted white GPS position/altitude sigma (m)
  double gps_white_sigma_max_m = 5.0;
  double gps_velocity_sigma_min_mps = 0.02;  ///< bounds of both adapted GPS velocity sigmas (m/s)
  double gps_velocity_sigma_max_mps = 2.0;
  double nhc_sigma_min_mps = 0.02;       ///< bounds of the adapted constraint sigma (m/s)
  double nhc_sigma_max_mps = 2.0;
  double mag_heading_sigma_min_deg = 0.1;  ///< bounds of the adapted magnetometer heading sigma per block (deg)
  double mag_heading_sigma_max_deg = 20.0;

  /// Local gravity override (m/s^2); unset = the dump's value or WGS84 normal gravity.
  std::optional<double> gravity_mps2;

  [[nodiscard]] std::vector<std::string> validate() const;
};

}  // namespace bbx::nav
