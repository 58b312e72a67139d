#pragma once
// A scenario: the timeline of motion segments plus everything needed to simulate it (sensor
// configuration, device errors, Earth, GPS, firmware-rig events). Built from JSON
// (scenario_json.hpp) or in code (scenario_builders.hpp). Every field and default is documented in
// docs/scenarios.md; frames in docs/conventions.md.
#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include <bbx/sim/device_errors.hpp>
#include <bbx/sim/earth.hpp>

namespace bbx::sim {

/// An invalid scenario: thrown by the scenario reader (scenario_json.hpp) with the JSON path of the
/// field, and by Trajectory (trajectory.hpp) when Scenario::validate() fails or a segment chain is
/// impossible, with the segment as the path.
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string source, std::string path, std::string what)
      : std::runtime_error(source + ": " + path + ": " + what),
        source_(std::move(source)), path_(std::move(path)) {}
  [[nodiscard]] const std::string& source() const { return source_; }  ///< file name or "<string>"
  [[nodiscard]] const std::string& path() const { return path_; }      ///< JSON pointer of the field

 private:
  std::string source_;
  std::string path_;
};

/// Which MPU axis points up in a "face" pose (six-point procedure, thesis 2.2.2).
enum class Face { x_up, x_down, y_up, y_down, z_up, z_down };

/// Hold a fixed attitude (device at rest). Reached from the previous attitude by a smooth
/// single-axis slew lasting transition_s (part of this segment's duration).
struct PoseSegment {
  double duration_s = 10.0;
  double transition_s = 2.0;
  /// Vehicle (body) attitude, ZYX Euler angles of ned_from_body: heading clockwise from north.
  double heading_deg = 0.0;
  double pitch_deg = 0.0;
  double roll_deg = 0.0;
  /// If set, the MPU axis `face` points up instead and heading_deg is the azimuth of the next MPU
  /// axis (x->y->z->x); pitch/roll are ignored.
  std::optional<Face> face;
  /// Keep the attitude the previous segment ended with (e.g. rest after a crash); the angles and
  /// face are then ignored.
  bool hold = false;
};

/// Rotation about a fixed body axis at a constant rate, with raised-cosine rate ramps.
struct RotationSegment {
  double duration_s = 5.0;
  Eigen::Vector3d axis_body = Eigen::Vector3d::UnitZ();  ///< normalised internally
  double rate_dps = 90.0;
  double ramp_s = 0.5;
};

/// Seeded "rapid disordered rotation" (thesis Simulation 2). The attitude is
/// R0 * Exp(r(t)) with r(t) a windowed sum of sinusoids; it returns to R0 at the end.
struct RandomRotationSegment {
  double duration_s = 20.0;
  double rms_rate_dps = 150.0;  ///< approximate rms of |w|
  double max_frequency_hz = 1.5;
  int components = 6;           ///< sinusoids per axis
  std::uint64_t seed = 1;       ///< motion seed (part of the truth, independent of the noise seed)
  double ramp_s = 1.0;
};

/// Slow tumble for magnetometer calibration: R0 Rz(0.618 psi(t)) Rx(theta(t)) Rz(psi(t)) (body
/// axes), psi spinning at spin_rate_dps, theta swinging 0 -> tilt_max -> 0 tilt_cycles times.
/// tilt_max 180: every direction sweeps the full sphere; smaller values give a cap of half-angle
/// tilt_max around body z for a vector that is along body z at the start.
struct TumbleSegment {
  double duration_s = 60.0;
  double spin_rate_dps = 60.0;
  double tilt_max_deg = 180.0;
  double tilt_cycles = 1.0;
  double ramp_s = 1.0;
};

/// Planar driving: speed goes smoothly (raised cosine) from the current speed to speed_end_kmh,
/// heading turns by turn_deg and the road pitch goes to slope_deg (grade, + = uphill) over the
/// segment. Body x follows the velocity; roll is kept.
struct DriveSegment {
  double duration_s = 10.0;
  double speed_end_kmh = 50.0;
  double turn_deg = 0.0;
  double slope_deg = 0.0;
};

enum class PulseShape { haversine, half_sine, recorded };

/// Crash pulse: a translational acceleration pulse along a fixed NED direction (the body
/// direction at the pulse start), optional spin/rollover, then a smooth stop to rest.
struct CrashSegment {
  PulseShape shape = PulseShape::haversine;
  double duration_s = 0.1;  ///< pulse duration
  /// Pulse size: exactly one of delta_v_kmh / peak_g. If neither: delta-V = current speed.
  std::optional<double> delta_v_kmh;
  std::optional<double> peak_g;
  /// Principal direction of force: angle in the body x-y plane from +x towards +y from which the
  /// force arrives. 0 frontal, 180 rear, 90 struck on the right side, -90 on the left side.
  /// The acceleration is along -(cos pdof, sin pdof, 0) in the body frame.
  double pdof_deg = 0.0;
  /// Recorded shape: (t_s, accel in any unit) points, piecewise linear, scaled to the pulse size.
  std::vector<std::array<double, 2>> recorded;
  double yaw_change_deg = 0.0;  ///< spin about body z during rotation_s
  double roll_deg = 0.0;        ///< rollover about body x during rotation_s (360 = one roll)
  double rotation_s = 0.0;      ///< 0 = same as duration_s
  double stop_s = 1.0;          ///< after the pulse the residual velocity decays to 0 in stop_s
};

using Segment = std::variant<PoseSegment, RotationSegment, RandomRotationSegment, TumbleSegment,
                             DriveSegment, CrashSegment>;

/// Translational vibration overlay (engine tone + band-limited road noise) in NED, active in
/// [t_start_s, t_end_s] with raised-cosine ramps. It is real motion: it enters position, velocity,
/// acceleration and hence the specific force.
struct Vibration {
  double t_start_s = 0.0;
  double t_end_s = 0.0;
  double ramp_s = 1.0;
  double engine_hz = 30.0;
  double engine_accel_mps2 = 0.3;   ///< amplitude of the engine tone
  double road_accel_rms_mps2 = 0.3; ///< rms of the road noise over the band
  double road_band_low_hz = 2.0;
  double road_band_high_hz = 25.0;
  int road_components = 24;
  Eigen::Vector3d axis_weights_ned = Eigen::Vector3d(0.3, 0.3, 1.0);  ///< relative per NED axis
  std::uint64_t seed = 7;  ///< motion seed (truth)
};

/// MPU + AK8963 configuration used by the offline simulation (the rig passes its own at runtime).
/// Defaults: thesis Defs.h operation settings (100 Hz, +-8 g, +-2000 dps) with DLPF code 3.
struct SensorConfig {
  int accel_fs_code = 2;
  int gyro_fs_code = 3;
  int dlpf_code = 3;
  int accel_dlpf_code = 3;
  int smplrt_div = 9;
  int mag_output_bits = 16;
  int mag_mode = 6;  ///< CNTL1 MODE: 6 = continuous 2 (100 Hz), 2 = continuous 1 (8 Hz)
};

struct FixLoss {
  double t_start_s = 0.0;
  double t_end_s = 0.0;
};

/// GPS receiver: NMEA 0183 RMC, GGA, GSA, VTG at rate_hz on UART3.
struct GpsParams {
  bool enabled = true;
  double rate_hz = 1.0;           ///< 1, 5 or 10
  double origin_lat_deg = -15.7939;  ///< Brasilia (Esplanada dos Ministerios)
  double origin_lon_deg = -47.8828;
  double origin_alt_m = 1172.0;
  std::string utc_start = "2021-06-01T12:00:00Z";  ///< UTC at t_s = 0 (ISO 8601, Z)
  double horizontal_sigma_m = 1.5;   ///< per axis, first-order Gauss-Markov
  double vertical_sigma_m = 3.0;
  double position_correlation_s = 30.0;
  double speed_sigma_mps = 0.05;
  /// Doppler velocity error per horizontal NED axis (white, m/s): the RMC speed and course come
  /// from the noisy velocity, so the course carries velocity_sigma / speed of noise across the
  /// track, as a receiver that does not smooth its course. 0 = off: the course is exact.
  double velocity_sigma_mps = 0.0;
  int satellites = 9;
  double hdop = 0.9;
  double vdop = 1.4;
  double pdop = 1.7;
  double latency_s = 0.05;  ///< first byte of an epoch's sentences after the epoch
  int baud = 9600;          ///< UART bytes take 10 bits each
  std::vector<FixLoss> fix_loss;
};

enum class EventKind { serial, button };
enum class Button { select, up, down, left, right };

/// A timed input for the firmware rig: serial bytes on UART0 or a keypad press.
struct ScenarioEvent {
  double t_s = 0.0;
  EventKind kind = EventKind::serial;
  std::string text;              ///< serial: bytes to send (JSON string, escapes allowed)
  Button button = Button::select;
  double hold_s = 0.2;           ///< button: press duration
};

struct Scenario {
  std::string name;
  std::string description;
  std::uint64_t seed = 1;  ///< default noise seed (bbx-sim --seed overrides)
  /// Attitude at t = 0 (vehicle body, ZYX Euler of ned_from_body), position at the NED origin.
  double initial_heading_deg = 0.0;
  double initial_pitch_deg = 0.0;
  double initial_roll_deg = 0.0;
  /// Mounting: body_from_mpu rotation. Default: the thesis box, MPU -x forward, +y right, -z down.
  Eigen::Matrix3d body_from_mpu = Eigen::Vector3d(-1.0, 1.0, -1.0).asDiagonal();
  std::vector<Segment> segments;
  std::vector<Vibration> vibration;
  SensorConfig sensor;
  DeviceErrors errors;
  EarthParams earth;
  GpsParams gps;
  std::vector<ScenarioEvent> events;

  [[nodiscard]] double duration_s() const;
  /// Reasons the scenario cannot be simulated (empty = valid), each naming the field.
  [[nodiscard]] std::vector<std::string> validate() const;
};

[[nodiscard]] double segment_duration_s(const Segment& segment);

}  // namespace bbx::sim
