#include <bbx/sim/scenario_builders.hpp>

#include <cmath>

#include <fmt/format.h>

#include <Eigen/Geometry>

#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>

#include "profiles.hpp"
#include "random.hpp"
#include "rotation.hpp"

namespace bbx::sim {

namespace {

/// Seconds covering n ticks at the scenario's sample rate (first tick at t = 0).
double ticks_s(const Scenario& s, int n) {
  return static_cast<double>(n - 1) * static_cast<double>(1 + s.sensor.smplrt_div) * 1e-3;
}

PoseSegment level_pose(double heading_deg, double duration_s, double transition_s = 0.0) {
  PoseSegment p;
  p.heading_deg = heading_deg;
  p.duration_s = duration_s;
  p.transition_s = transition_s;
  return p;
}

/// Sets the initial attitude to a level device with the given MPU axis up (thesis box: body level).
Scenario base(const std::string& name, int accel_fs_code, int gyro_fs_code) {
  Scenario s;
  s.name = name;
  s.sensor.accel_fs_code = accel_fs_code;
  s.sensor.gyro_fs_code = gyro_fs_code;
  s.gps.enabled = false;
  return s;
}

}  // namespace

Scenario static_capture(int n_samples, int accel_fs_code, int gyro_fs_code, double heading_deg) {
  Scenario s = base("static_capture", accel_fs_code, gyro_fs_code);
  s.description = fmt::format("{} static samples, device level", n_samples);
  s.initial_heading_deg = heading_deg;
  // 1 s settle so the DLPF (reset on the first sample) and the capture start clean.
  s.segments.emplace_back(level_pose(heading_deg, 1.0 + ticks_s(s, n_samples)));
  return s;
}

Scenario six_point_poses(int accel_fs_code, double hold_s, double transition_s, double button_delay_s) {
  Scenario s = base("six_point_poses", accel_fs_code, 0);
  s.description = "six-point accelerometer poses (thesis 2.2.2): x up/down, y up/down, z up/down";
  s.sensor.dlpf_code = 6;
  s.sensor.accel_dlpf_code = 6;
  double t = 0.0;
  for (Face f : {Face::x_up, Face::x_down, Face::y_up, Face::y_down, Face::z_up, Face::z_down}) {
    PoseSegment p;
    p.face = f;
    p.heading_deg = 30.0;
    p.transition_s = transition_s;
    p.duration_s = transition_s + hold_s;
    s.segments.emplace_back(p);
    ScenarioEvent e;
    e.kind = EventKind::button;
    e.button = Button::select;
    e.t_s = t + transition_s + button_delay_s;
    s.events.push_back(e);
    t += p.duration_s;
  }
  return s;
}

Scenario multi_pose_static(int poses, int accel_fs_code, double hold_s) {
  Scenario s = base("multi_pose_static", accel_fs_code, 0);
  s.description = fmt::format("{} static orientations spread over the sphere", poses);
  const double golden = detail::kPi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < poses; ++i) {
    // Fibonacci sphere point for the body "up" direction, converted to roll/pitch.
    const double z = 1.0 - 2.0 * (i + 0.5) / poses;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const Eigen::Vector3d up(r * std::cos(golden * i), r * std::sin(golden * i), z);
    PoseSegment p;
    p.heading_deg = 17.0 * i;
    p.roll_deg = std::atan2(up.y(), up.z()) / bbx::imu::rad_per_deg;
    p.pitch_deg = std::clamp(std::asin(std::clamp(up.x(), -1.0, 1.0)) / bbx::imu::rad_per_deg, -85.0, 85.0);
    p.transition_s = 2.0;
    p.duration_s = 2.0 + hold_s;
    s.segments.emplace_back(p);
  }
  return s;
}

Scenario mag_tumble(int n_samples, double tilt_max_deg, double spin_rate_dps) {
  Scenario s = base("mag_tumble", 2, 3);
  s.description = fmt::format("magnetometer tumble, tilt up to {} deg", tilt_max_deg);
  if (tilt_max_deg < 180.0) {
    // Start with body z along the field so the field covers a cap around body z.
    const Eigen::Vector3d m = s.earth.field_ned_uT().normalized();
    const Eigen::Matrix3d r =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), m).toRotationMatrix();
    const Eigen::Vector3d e = detail::euler_zyx(r) / bbx::imu::rad_per_deg;
    s.initial_heading_deg = e(0);
    s.initial_pitch_deg = e(1);
    s.initial_roll_deg = e(2);
  }
  TumbleSegment t;
  t.duration_s = ticks_s(s, n_samples);
  t.spin_rate_dps = spin_rate_dps;
  t.tilt_max_deg = tilt_max_deg;
  t.tilt_cycles = 0.5;  // one sweep 0 -> tilt_max: the most even coverage (docs/scenarios.md)
  t.ramp_s = std::min(1.0, 0.1 * t.duration_s);
  s.segments.emplace_back(t);
  return s;
}

Scenario car_like(double duration_s, double max_slope_deg, std::uint64_t motion_seed) {
  Scenario s = base("car_like", 2, 3);
  s.description = "car-like drive: all headings, small pitch from road slopes, roll 0";
  s.gps.enabled = true;
  detail::Rng rng(motion_seed, detail::Stream::motion);
  s.segments.emplace_back(level_pose(0.0, 2.0));
  DriveSegment start;
  start.duration_s = 8.0;
  start.speed_end_kmh = 40.0;
  s.segments.emplace_back(start);
  double t = 10.0;
  while (t < duration_s - 1e-9) {
    DriveSegment d;
    d.duration_s = std::min(duration_s - t, rng.uniform(6.0, 12.0));
    d.speed_end_kmh = rng.uniform(20.0, 70.0);
    d.turn_deg = rng.uniform(-120.0, 120.0);
    d.slope_deg = rng.uniform(-max_slope_deg, max_slope_deg);
    s.segments.emplace_back(d);
    t += d.duration_s;
  }
  Vibration v;
  v.t_start_s = 2.0;
  v.t_end_s = duration_s;
  v.seed = motion_seed + 100;
  s.vibration.push_back(v);
  return s;
}

Scenario thesis_simulation_1() {
  Scenario s;
  s.name = "thesis_simulation_1";
  s.description = "Thesis 4.3.2: point the box W, N, E, W, N, W for 20 s each (120 s)";
  s.initial_heading_deg = -90.0;
  for (double h : {-90.0, 0.0, 90.0, -90.0, 0.0, -90.0}) s.segments.emplace_back(level_pose(h, 20.0, 3.0));
  return s;
}

Scenario thesis_simulation_2() {
  Scenario s;
  s.name = "thesis_simulation_2";
  s.description = "Thesis 4.3.3: rotate fast 20 s, north 20 s, rotate 20 s, north 20 s, rotate 5 s, north 5 s";
  s.initial_heading_deg = 0.0;
  std::uint64_t seed = 21;
  for (double d : {20.0, 20.0, 5.0}) {
    RandomRotationSegment r;
    r.duration_s = d;
    r.seed = seed++;
    r.ramp_s = d >= 10.0 ? 1.0 : 0.5;
    s.segments.emplace_back(r);
    s.segments.emplace_back(level_pose(0.0, d, 0.0));
  }
  return s;
}

}  // namespace bbx::sim
