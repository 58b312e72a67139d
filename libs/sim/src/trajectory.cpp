#include <bbx/sim/trajectory.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include <bbx/imu/units.hpp>
#include <bbx/sim/scenario.hpp>

#include "attitude_models.hpp"
#include "rotation.hpp"
#include "vehicle_models.hpp"

namespace bbx::sim {

namespace {

using detail::CrashModel;
using detail::DriveModel;
using detail::Kin;
using detail::kDeg;
using detail::Model;
using detail::PoseModel;
using detail::Pulse;
using detail::RandomRotationModel;
using detail::RotationModel;
using detail::TumbleModel;
using detail::VibrationModel;
using Eigen::Matrix3d;
using Eigen::Vector3d;

Matrix3d face_ned_from_mpu(Face face, double heading_rad) {
  int a = 0;
  double up = 1.0;
  switch (face) {
    case Face::x_up: a = 0; up = 1.0; break;
    case Face::x_down: a = 0; up = -1.0; break;
    case Face::y_up: a = 1; up = 1.0; break;
    case Face::y_down: a = 1; up = -1.0; break;
    case Face::z_up: a = 2; up = 1.0; break;
    case Face::z_down: a = 2; up = -1.0; break;
  }
  const int b = (a + 1) % 3;
  const int c = (a + 2) % 3;
  Matrix3d r;
  r.col(a) = Vector3d(0.0, 0.0, -up);  // NED: up is -z
  r.col(b) = Vector3d(std::cos(heading_rad), std::sin(heading_rad), 0.0);
  r.col(c) = r.col(a).cross(r.col(b));
  return r;
}

}  // namespace

struct Trajectory::Impl {
  std::vector<std::unique_ptr<Model>> models;
  std::vector<double> starts;
  std::vector<VibrationModel> vibrations;
  std::vector<CrashTruth> crashes;
  Kin initial;
  Matrix3d body_from_mpu = Matrix3d::Identity();
  Vector3d gravity_ned = Vector3d::Zero();
  Vector3d field_ned = Vector3d::Zero();
  double duration = 0.0;
};

Trajectory::Trajectory(const Scenario& scenario) : impl_(std::make_unique<Impl>()) {
  const std::vector<std::string> problems = scenario.validate();
  if (!problems.empty()) throw ScenarioError(scenario.name, "", problems.front());
  Impl& m = *impl_;
  m.body_from_mpu = scenario.body_from_mpu;
  m.gravity_ned = scenario.earth.gravity_ned_mps2();
  m.field_ned = scenario.earth.field_ned_uT();
  m.initial.ned_from_body = detail::from_euler_zyx(scenario.initial_heading_deg * kDeg,
                                                   scenario.initial_pitch_deg * kDeg,
                                                   scenario.initial_roll_deg * kDeg);
  Kin state = m.initial;
  double t = 0.0;
  for (std::size_t i = 0; i < scenario.segments.size(); ++i) {
    const std::string where = fmt::format("/segments/{}", i);
    const Segment& seg = scenario.segments[i];
    const double speed = state.v_ned_mps.norm();
    const bool moving_allowed =
        std::holds_alternative<DriveSegment>(seg) || std::holds_alternative<CrashSegment>(seg);
    if (!moving_allowed && speed > 1e-6) {
      throw ScenarioError(scenario.name, where,
                          fmt::format("starts while moving ({:.6f} m/s); only drive and crash "
                                      "segments may start in motion (give the crash a stop_s)",
                                      speed));
    }
    state.w_body_rads.setZero();
    state.a_ned_mps2.setZero();
    std::unique_ptr<Model> model;
    if (const auto* pose = std::get_if<PoseSegment>(&seg)) {
      Matrix3d target;
      if (pose->hold) {
        target = state.ned_from_body;
      } else if (pose->face) {
        target = face_ned_from_mpu(*pose->face, pose->heading_deg * kDeg) *
                 m.body_from_mpu.transpose();
      } else {
        target = detail::from_euler_zyx(pose->heading_deg * kDeg, pose->pitch_deg * kDeg,
                                        pose->roll_deg * kDeg);
      }
      model = std::make_unique<PoseModel>(*pose, state, target);
    } else if (const auto* rot = std::get_if<RotationSegment>(&seg)) {
      model = std::make_unique<RotationModel>(*rot, state);
    } else if (const auto* rnd = std::get_if<RandomRotationSegment>(&seg)) {
      model = std::make_unique<RandomRotationModel>(*rnd, state);
    } else if (const auto* tum = std::get_if<TumbleSegment>(&seg)) {
      model = std::make_unique<TumbleModel>(*tum, state);
    } else if (const auto* drv = std::get_if<DriveSegment>(&seg)) {
      const Vector3d e = detail::euler_zyx(state.ned_from_body);
      if (std::abs(e(1)) > 80.0 * kDeg) {
        throw ScenarioError(scenario.name, where, "drive segment starts with |pitch| > 80 deg");
      }
      const Vector3d d(std::cos(e(1)) * std::cos(e(0)), std::cos(e(1)) * std::sin(e(0)),
                       -std::sin(e(1)));
      if ((state.v_ned_mps - speed * d).norm() > 1e-6 * (1.0 + speed)) {
        throw ScenarioError(scenario.name, where,
                            "drive segment starts with a velocity not along the body x axis "
                            "(after a crash, give the crash a stop_s)");
      }
      model = std::make_unique<DriveModel>(*drv, state);
    } else if (const auto* crash = std::get_if<CrashSegment>(&seg)) {
      const Pulse pulse(crash->shape, crash->duration_s, crash->recorded);
      double dv = speed;
      if (crash->delta_v_kmh) dv = *crash->delta_v_kmh / 3.6;
      if (crash->peak_g) dv = *crash->peak_g * bbx::imu::standard_gravity_mps2 / pulse.peak();
      const double rot_s = crash->rotation_s > 0.0 ? crash->rotation_s : pulse.duration_s();
      const double dur = std::max(pulse.duration_s() + crash->stop_s, rot_s);
      auto cm = std::make_unique<CrashModel>(*crash, state, pulse, dv, dur);
      CrashTruth ct;
      ct.segment = i;
      ct.t0_s = t;
      ct.duration_s = pulse.duration_s();
      ct.peak_mps2 = dv * pulse.peak();
      ct.delta_v_mps = dv;
      ct.direction_ned = cm->u_ned();
      ct.delta_v_body_mps = cm->u_body() * dv;
      ct.pdof_deg = crash->pdof_deg;
      ct.shape = crash->shape == PulseShape::haversine   ? "haversine"
                 : crash->shape == PulseShape::half_sine ? "half_sine"
                                                         : "recorded";
      m.crashes.push_back(ct);
      model = std::move(cm);
    }
    m.starts.push_back(t);
    t += model->duration_s();
    state = model->at(model->duration_s());
    m.models.push_back(std::move(model));
  }
  m.duration = t;
  for (const Vibration& v : scenario.vibration) m.vibrations.emplace_back(v);
}

Trajectory::~Trajectory() = default;
Trajectory::Trajectory(Trajectory&&) noexcept = default;
Trajectory& Trajectory::operator=(Trajectory&&) noexcept = default;

double Trajectory::duration_s() const { return impl_->duration; }
const std::vector<CrashTruth>& Trajectory::crashes() const { return impl_->crashes; }
const std::vector<double>& Trajectory::segment_starts_s() const { return impl_->starts; }

TruthState Trajectory::at(double t_s) const {
  const Impl& m = *impl_;
  const double t = std::clamp(t_s, 0.0, m.duration);
  Kin k = m.initial;
  std::size_t seg = 0;
  if (!m.models.empty()) {
    const auto it = std::upper_bound(m.starts.begin(), m.starts.end(), t);
    seg = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (it - m.starts.begin()) - 1));
    k = m.models[seg]->at(t - m.starts[seg]);
  }
  for (const VibrationModel& v : m.vibrations) v.add(t, k);

  TruthState s;
  s.t_s = t_s;
  s.segment = seg;
  const Matrix3d ned_from_mpu = k.ned_from_body * m.body_from_mpu;
  s.ned_from_body = detail::to_quat(k.ned_from_body);
  s.ned_from_mpu = detail::to_quat(ned_from_mpu);
  s.gyro_in_mpu_rads = m.body_from_mpu.transpose() * k.w_body_rads;
  s.accel_in_mpu_mps2 = ned_from_mpu.transpose() * (k.a_ned_mps2 - m.gravity_ned);
  s.mag_in_mag_uT = detail::mag_from_mpu() * ned_from_mpu.transpose() * m.field_ned;
  s.position_ned_m = k.p_ned_m;
  s.velocity_ned_mps = k.v_ned_mps;
  s.accel_ned_mps2 = k.a_ned_mps2;
  s.speed_mps = k.v_ned_mps.norm();
  const Vector3d e = detail::euler_zyx(k.ned_from_body) / kDeg;
  s.heading_deg = e(0);
  s.pitch_deg = e(1);
  s.roll_deg = e(2);
  s.crash_delta_v_body_mps = k.crash_dv_body_mps;
  return s;
}

}  // namespace bbx::sim
