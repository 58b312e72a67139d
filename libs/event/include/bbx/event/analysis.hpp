#pragma once
// Crash-event analysis of one dump: Part 563 events in the vehicle frame with delta-V tables,
// PDOF, clipping bounds, GPS cross-check, pre-crash and rollover tables and the UTC of time zero.
// Pure library: no I/O. Method and every output field: docs/bbx-event.md.
//
//   auto m = bbx::vehicle::estimate_mounting(calibrated, dump.gps.records);
//   auto a = bbx::event::analyze(calibrated, dump.gps.records, info, m);
#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <bbx/event/part563.hpp>
#include <bbx/imu/sample.hpp>
#include <bbx/parse/records.hpp>
#include <bbx/vehicle/mounting.hpp>

namespace bbx::event {

/// What the analysis needs to know about the capture besides the samples.
struct CaptureInfo {
  std::string input_sha256;
  std::string tool_version;
  double sample_period_s = 0.01;
  int accel_fs_code = 2;       ///< ACCEL_FS_SEL of the recording (m header)
  int accel_dlpf_code = 3;     ///< A_DLPF_CFG of the recording
  int gyro_dlpf_code = 3;      ///< DLPF_CFG of the recording
  std::optional<double> device_trigger_s;  ///< t_s of the device trigger sample, if any
  std::size_t missing_samples = 0;         ///< declared positions without a sample
};

/// Speed at 100 Hz from another estimator (e.g. libs/nav): the seam for a GPS-aided inertial
/// speed. Empty: the analysis uses the GPS speed (1 Hz, interpolated).
struct SpeedSeries {
  std::string source;                  ///< e.g. "GPS-aided inertial (bbx-nav)"
  std::vector<double> t_s, speed_kmh;  ///< chronological
  std::vector<double> speed_sigma_kmh;  ///< 1-sigma of each speed_kmh (empty: not known)
};

struct EventParams {
  Part563Params part563;
  /// A sample is at full scale when |raw| >= clip_fraction * 32768 on an accel axis (0.5..1).
  /// Below 1 because the MPU-9250 clips before its low-pass filter: the filtered plateau sits just
  /// below full scale.
  double clip_fraction = 0.95;
  double gravity_mps2 = 9.7808439;       ///< local gravity (m/s^2)
  /// Gravity reference window before time zero [start, end] (s relative to time zero, < 0).
  double gravity_window_start_s = -1.0;
  double gravity_window_end_s = -0.1;
  /// An event starting less than this after the previous event's end keeps that event's gravity
  /// reference, carried by the gyro (s, >= 0).
  double gravity_carry_s = 5.0;
  /// Upper bound of a clipped delta-V: the largest pulse-model fit times (1 + this) (>= 0).
  double pulse_model_margin = 0.10;
  double gps_speed_sigma_kmh = 0.36;     ///< 1-sigma GPS speed noise (km/h)
  /// 1-sigma residual accel offset after calibration (m/s^2): delta-V uncertainty per second.
  double accel_offset_sigma_mps2 = 0.05;
  /// 1-sigma relative accelerometer scale error (0..0.1): delta-V bounds widen by 2 sigma of it.
  /// About 0.5 % after a six-point calibration (default); uncalibrated the MPU-9250's sensitivity
  /// tolerance is +-3 % (datasheet 3.1: uncalibrated_accel_scale_sigma).
  double accel_scale_sigma = 0.005;
  double heading_min_speed_kmh = 5.0;    ///< below this the GPS course is not a heading
  [[nodiscard]] std::vector<std::string> validate() const;
};

inline constexpr double uncalibrated_accel_scale_sigma = 0.015;

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

/// One row of the delta-V table (10 ms steps from time zero). Signed body-frame components;
/// "lower"/"upper" are the bounds in magnitude (lower = recorded signal, upper = pulse model).
struct DeltaVRow {
  double t_ms = 0.0;
  double dv_long_kmh = 0.0, dv_lat_kmh = 0.0, dv_resultant_kmh = 0.0;
  double dv_long_lower_kmh = 0.0, dv_long_upper_kmh = 0.0;
  double dv_lat_lower_kmh = 0.0, dv_lat_upper_kmh = 0.0;
  double dv_resultant_lower_kmh = 0.0, dv_resultant_upper_kmh = 0.0;
};

struct PrecrashRow {
  double t_s = 0.0;  ///< relative to time zero
  std::optional<double> speed_kmh;
  double accel_long_mps2 = 0.0;  ///< specific force along body x (includes g sin(pitch))
  double accel_lat_mps2 = 0.0;   ///< along body y (includes g sin(roll))
  double yaw_rate_dps = 0.0;     ///< about body z (down): + turning right
  std::optional<double> heading_deg;  ///< GPS course over ground, true north
  double roll_deg = 0.0;         ///< quasi-static tilt (docs/bbx-event.md)
  double pitch_deg = 0.0;
};

struct RollRow {
  double t_s = 0.0;   ///< relative to time zero
  double roll_deg = 0.0;
};

struct ClipInfo {
  bool clipped = false;
  std::optional<double> first_clipped_s;   ///< first sample at or near full scale
  std::size_t clipped_samples = 0;         ///< samples with an axis at or near full scale
  double full_scale_g = 0.0;
  std::string model;                       ///< pulse model that gave the estimate
  std::string note;
};

struct GpsCheck {
  bool available = false;
  double value_kmh = 0.0;        ///< speed before - speed after (magnitudes)
  double uncertainty_kmh = 0.0;  ///< 1-sigma
  double speed_before_kmh = 0.0, speed_after_kmh = 0.0;
  std::string finding;           ///< agreement statement or the disagreement
};

struct EventResult {
  int number = 0;
  double time_zero_s = 0.0;
  std::string time_zero_axis;
  std::optional<double> time_from_previous_s;  ///< time zero minus the previous time zero
  std::optional<std::string> time_zero_utc;
  double utc_error_s = 0.0;       ///< 1-sigma of the sample clock -> UTC mapping
  double end_s = 0.0;
  bool end_found = true;
  std::optional<double> device_trigger_s;
  std::optional<double> trigger_minus_time_zero_s;
  double dv_long_max_kmh = 0.0, dv_lat_max_kmh = 0.0, dv_resultant_max_kmh = 0.0;  ///< signed long/lat
  double time_of_max_ms = 0.0;    ///< of the resultant maximum
  Interval dv_long_bounds_kmh, dv_lat_bounds_kmh, dv_resultant_bounds_kmh;  ///< magnitudes
  double pdof_deg = 0.0;          ///< 0 from dead ahead, clockwise (+90 from the right)
  double peak_accel_g = 0.0;      ///< horizontal resultant, recorded (a lower bound if clipped)
  double pulse_duration_ms = 0.0; ///< end of event - time zero
  double yaw_change_deg = 0.0, roll_change_deg = 0.0, pitch_change_deg = 0.0;
  ClipInfo clip;
  GpsCheck gps;
  std::optional<double> speed_at_time_zero_kmh;
  /// 1-sigma of it: the series' sigma (libs/nav), or EventParams::gps_speed_sigma_kmh for GPS.
  std::optional<double> speed_at_time_zero_sigma_kmh;
  std::vector<DeltaVRow> table;
  std::vector<PrecrashRow> precrash_2hz, precrash_10hz;
  std::vector<RollRow> rollover;
  double max_roll_rate_dps = 0.0;
  /// 563.8(b) style acceleration export: samples from NFP to NLP (relative to time zero) at TS.
  int nfp = 0, nlp = 0;
  std::vector<std::array<double, 3>> accel_g;  ///< long, lat, normal (specific force + gravity)
  std::vector<std::string> findings;
};

struct Analysis {
  std::string input_sha256;
  std::string tool_version;
  vehicle::Mounting mounting;
  std::string speed_source;
  double sample_period_s = 0.01;
  std::vector<EventResult> events;
  std::vector<std::string> limitations;
};

/// samples: calibrated, MPU frame, chronological on the dump's t_s axis. Throws
/// std::invalid_argument on invalid params or a mounting whose valid flag is false.
[[nodiscard]] Analysis analyze(std::span<const imu::ImuSample> samples,
                               std::span<const parse::GpsRecord> gps, const CaptureInfo& info,
                               const vehicle::Mounting& mounting, const EventParams& params = {},
                               const SpeedSeries& speed = {});

}  // namespace bbx::event
