#pragma once
// How the box is mounted in the vehicle: the rotation body_from_mpu (SAE J670 body axes: x
// forward, y right, z down; docs/conventions.md "Mounting in the vehicle"), estimated from a dump
// alone or given by the user. Shared by libs/event and libs/nav; the method is in docs/vehicle.md.
//
//   auto m = bbx::vehicle::estimate_mounting(calibrated_samples, gps_records);
//   if (m.valid) v_body = m.body_from_mpu * v_mpu;
//
// Inputs are on the dump's t_s axis: IMU samples calibrated (bbx::calib::apply_calibration), MPU
// frame, chronological; GPS records as parsed (only RMC speed_knots, valid_fix and the fix time fix_t_s are
// used: the format-1 VTG km/h speed belongs to the previous epoch).
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include <bbx/imu/sample.hpp>
#include <bbx/parse/records.hpp>

namespace bbx::vehicle {

/// Tuning of the estimate. Every member: unit, range, effect.
struct MountingParams {
  /// Rest detection: non-overlapping windows of this length (s, 0.2..10).
  double rest_window_s = 1.0;
  /// A rest window has every gyro axis' standard deviation below this (rad/s, > 0).
  double rest_gyro_std_max_rads = 0.01;
  /// ... every accel axis' standard deviation below this (m/s^2, > 0; engine idle vibration).
  double rest_accel_std_max_mps2 = 0.15;
  /// ... | |mean accel| - gravity | below this (m/s^2, > 0).
  double rest_norm_tolerance_mps2 = 0.3;
  /// ... and GPS speed (when a valid fix lies within 1.5 s) below this (m/s, >= 0).
  double rest_speed_max_mps = 0.5;
  /// Rest windows whose "down" lies farther than this from the majority are rejected (deg, 0..90;
  /// e.g. a car at rest on its roof after a rollover).
  double rest_cluster_deg = 5.0;
  /// Local gravity magnitude used by the rest test (m/s^2).
  double gravity_mps2 = 9.7808439;
  /// Consecutive fixes further apart than this are not paired (s, > 0).
  double gps_max_gap_s = 1.5;
  /// GPS intervals holding a sample with |accel| above this are skipped (g, > 1; crash pulses).
  double exclude_accel_g = 2.0;
  /// ... and the intervals after such a pulse until the car stops, at most this long (s, >= 0):
  /// a sliding or spinning car does not move along its x axis.
  double post_crash_skip_s = 10.0;
  /// GPS intervals holding a sample with |gyro| above this are skipped (deg/s, > 0; rollovers,
  /// spins).
  double exclude_rate_dps = 60.0;
  /// Minimum excitation sum over intervals of |a - mean a|^2, a = a_long + i a_lat ((m/s^2)^2,
  /// > 0) for a forward estimate (about 5 intervals at 1 m/s^2 from the mean).
  double min_excitation_mps2sq = 5.0;
  /// Assumed 1-sigma tilt of the road at the rest places (deg, >= 0): "down" at rest is the
  /// vehicle z axis only on level ground (road cross-slope is typically 1-2 %).
  double level_road_sigma_deg = 0.3;
  /// 1-sigma residual accelerometer offset after calibration (m/s^2, >= 0); tilts "down".
  double accel_offset_sigma_mps2 = 0.02;
  /// The estimate is declared valid only if its uncertainty is at most this (deg, > 0).
  double max_uncertainty_deg = 3.0;

  /// Problems with the values, each naming the member (empty = valid).
  [[nodiscard]] std::vector<std::string> validate() const;
};

/// What the estimate was built from.
struct MountingEvidence {
  std::size_t rest_windows = 0;           ///< rest windows used for "down"
  std::size_t rest_windows_rejected = 0;  ///< rest windows outside the majority cluster
  double rest_duration_s = 0.0;           ///< total time in the rest windows used
  std::size_t gps_intervals = 0;          ///< GPS speed intervals used for "forward"
  std::size_t gps_intervals_skipped = 0;  ///< skipped (gap, crash pulse, invalid fix)
  double excitation_mps2sq = 0.0;         ///< sum of |a_long + i a_lat|^2 over used intervals
  /// Fitted ratio of the measured horizontal specific force to the GPS-derived acceleration
  /// (1 expected; far from 1 means the forward fit is not trustworthy).
  double accel_scale = 0.0;
  double residual_rms_mps2 = 0.0;         ///< rms residual of the forward fit per axis
  /// |b| of the constant horizontal offset fitted with the forward axis (calibration residual and
  /// mean road grade, m/s^2).
  double horizontal_offset_mps2 = 0.0;
};

enum class MountingMethod { estimated, identity, seed, user };

[[nodiscard]] std::string_view to_string(MountingMethod m);

struct Mounting {
  Eigen::Matrix3d body_from_mpu = Eigen::Matrix3d::Identity();  ///< v_body = body_from_mpu v_mpu
  /// 1-sigma angle uncertainties (deg): of the down axis (tilt), of the forward axis about down
  /// (heading), and their root-sum-square (uncertainty_deg, 0 for identity/seed/user).
  double tilt_uncertainty_deg = 0.0;
  double heading_uncertainty_deg = 0.0;
  double uncertainty_deg = 0.0;
  MountingMethod method = MountingMethod::identity;
  MountingEvidence evidence;
  /// Verdict: true if body_from_mpu can be used (for estimates: enough evidence and the
  /// uncertainty within MountingParams::max_uncertainty_deg). problems says why not / caveats.
  bool valid = false;
  std::vector<std::string> problems;
};

/// Estimate body_from_mpu: down from the mean accelerometer at rest (majority cluster of rest
/// windows), forward from the least-squares fit of the horizontal specific force, averaged over
/// each GPS interval, to (dv/dt, v * yaw rate) from the GPS speed and the gyro (docs/vehicle.md).
/// Works for any rotation. Never throws on data; throws std::invalid_argument on invalid params.
[[nodiscard]] Mounting estimate_mounting(std::span<const imu::ImuSample> samples,
                                         std::span<const parse::GpsRecord> gps,
                                         const MountingParams& params = {});

/// The identity (box axes = vehicle axes).
[[nodiscard]] Mounting identity_mounting();
/// The thesis box, diag(-1, 1, -1) (docs/conventions.md): MPU -x forward, +y right, -z down.
[[nodiscard]] Mounting seed_mounting();
/// A user rotation: checked to be orthonormal with determinant +1 within 1e-3 (then the nearest
/// rotation is used); otherwise valid = false with the reason.
[[nodiscard]] Mounting user_mounting(const Eigen::Matrix3d& body_from_mpu, double uncertainty_deg = 0.0);
/// A mounting file's text (docs/vehicle.md "Mounting file"): JSON with "body_from_mpu" [3][3]
/// (row-major) and optional "uncertainty_deg"; event.json's "mounting" object is accepted too.
/// Errors give valid = false with the reason.
[[nodiscard]] Mounting mounting_from_json(std::string_view text);

/// The `--mounting` option shared by bbx-event and bbx-nav (docs/vehicle.md): "" or "estimate"
/// estimates from the dump, "identity" / "seed" name a fixed box, anything else is a mounting
/// file whose text the caller read (`file_text`).
[[nodiscard]] bool mounting_option_is_file(std::string_view option);
[[nodiscard]] Mounting mounting_for_option(std::string_view option, std::span<const imu::ImuSample> samples,
                                           std::span<const parse::GpsRecord> gps,
                                           std::string_view file_text = {});

/// Angle (deg) of the rotation a^T b: the distance between two mountings.
[[nodiscard]] double rotation_angle_deg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);

}  // namespace bbx::vehicle
