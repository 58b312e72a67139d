#include <bbx/sim/trajectory.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>
#include <bbx/sim/scenario_json.hpp>

#include "profiles.hpp"
#include "random.hpp"
#include "rotation.hpp"

namespace bbx::sim {

namespace {

using detail::kPi;
using Eigen::Matrix3d;
using Eigen::Vector3d;
constexpr double kDeg = bbx::imu::rad_per_deg;

/// Kinematic state of the vehicle body.
struct Kin {
  Matrix3d ned_from_body = Matrix3d::Identity();
  Vector3d w_body_rads = Vector3d::Zero();
  Vector3d p_ned_m = Vector3d::Zero();
  Vector3d v_ned_mps = Vector3d::Zero();
  Vector3d a_ned_mps2 = Vector3d::Zero();
  Vector3d crash_dv_body_mps = Vector3d::Zero();
};

class Model {
 public:
  explicit Model(double duration_s) : duration_s_(duration_s) {}
  virtual ~Model() = default;
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;
  [[nodiscard]] virtual Kin at(double tau) const = 0;
  [[nodiscard]] double duration_s() const { return duration_s_; }

 private:
  double duration_s_;
};

/// Rest kinematics (position held, zero velocity) with a given attitude and rate.
Kin at_rest(const Kin& start, const Matrix3d& r, const Vector3d& w) {
  Kin k = start;
  k.ned_from_body = r;
  k.w_body_rads = w;
  k.v_ned_mps.setZero();
  k.a_ned_mps2.setZero();
  return k;
}

class PoseModel final : public Model {
 public:
  PoseModel(const PoseSegment& s, const Kin& start, const Matrix3d& target)
      : Model(s.duration_s), start_(start), step_(std::min(s.transition_s, s.duration_s)) {
    const Eigen::AngleAxisd rel(start.ned_from_body.transpose() * target);
    angle_ = rel.angle();
    axis_ = rel.axis();
    if (angle_ < 1e-15) axis_ = Vector3d::UnitZ();
  }
  [[nodiscard]] Kin at(double tau) const override {
    const double s = step_.value(tau);
    const Matrix3d r = start_.ned_from_body * Eigen::AngleAxisd(angle_ * s, axis_).toRotationMatrix();
    return at_rest(start_, r, angle_ * step_.d1(tau) * axis_);
  }

 private:
  Kin start_;
  detail::SmoothStep step_;
  double angle_ = 0.0;
  Vector3d axis_ = Vector3d::UnitZ();
};

class RotationModel final : public Model {
 public:
  RotationModel(const RotationSegment& s, const Kin& start)
      : Model(s.duration_s), start_(start), ramp_(s.duration_s, s.ramp_s),
        axis_(s.axis_body.normalized()), rate_rads_(s.rate_dps * kDeg) {}
  [[nodiscard]] Kin at(double tau) const override {
    const double angle = rate_rads_ * ramp_.integral(tau);
    const Matrix3d r = start_.ned_from_body * Eigen::AngleAxisd(angle, axis_).toRotationMatrix();
    return at_rest(start_, r, rate_rads_ * ramp_.value(tau) * axis_);
  }

 private:
  Kin start_;
  detail::Ramp ramp_;
  Vector3d axis_;
  double rate_rads_;
};

class RandomRotationModel final : public Model {
 public:
  RandomRotationModel(const RandomRotationSegment& s, const Kin& start)
      : Model(s.duration_s), start_(start), window_(s.duration_s, s.ramp_s) {
    detail::Rng rng(s.seed, detail::Stream::motion);
    const int n = std::max(1, s.components);
    const double f_lo = std::min(0.2, 0.5 * s.max_frequency_hz);
    double sum_u2 = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
      for (int k = 0; k < n; ++k) {
        Wave w;
        w.axis = axis;
        w.omega = 2.0 * kPi * rng.uniform(f_lo, s.max_frequency_hz);
        w.phase = rng.uniform(0.0, 2.0 * kPi);
        w.amp = rng.uniform(0.5, 1.0);  // scaled below
        sum_u2 += w.amp * w.amp;
        waves_.push_back(w);
      }
    }
    // rms |r'| = c * sqrt(sum u^2 / 2) with amplitude u*c/omega per component.
    const double c = s.rms_rate_dps * kDeg * std::sqrt(2.0 / sum_u2);
    for (Wave& w : waves_) w.amp = w.amp * c / w.omega;
  }
  [[nodiscard]] Kin at(double tau) const override {
    Vector3d g = Vector3d::Zero();
    Vector3d gd = Vector3d::Zero();
    for (const Wave& w : waves_) {
      const auto i = static_cast<Eigen::Index>(w.axis);
      g(i) += w.amp * std::sin(w.omega * tau + w.phase);
      gd(i) += w.amp * w.omega * std::cos(w.omega * tau + w.phase);
    }
    const double win = window_.value(tau);
    const Vector3d r = win * g;
    const Vector3d rd = window_.d1(tau) * g + win * gd;
    const Matrix3d rot = start_.ned_from_body * detail::exp_map(r).toRotationMatrix();
    return at_rest(start_, rot, detail::right_jacobian(r) * rd);
  }

 private:
  struct Wave {
    int axis = 0;
    double omega = 0.0;
    double phase = 0.0;
    double amp = 0.0;
  };
  Kin start_;
  detail::Ramp window_;
  std::vector<Wave> waves_;
};

class TumbleModel final : public Model {
 public:
  TumbleModel(const TumbleSegment& s, const Kin& start)
      : Model(s.duration_s), start_(start), ramp_(s.duration_s, s.ramp_s),
        spin_rads_(s.spin_rate_dps * kDeg), tilt_max_rad_(s.tilt_max_deg * kDeg),
        tilt_omega_(2.0 * kPi * s.tilt_cycles / s.duration_s) {}
  [[nodiscard]] Kin at(double tau) const override {
    // R = R0 Rz(psi1) Rx(theta) Rz(psi2) (Z-X-Z): psi2 spins, theta swings, psi1 precesses at an
    // incommensurate rate so that every direction, not only body z, sweeps the sphere.
    const double spin = ramp_.integral(tau);
    const double spind = ramp_.value(tau);
    const double psi1 = kPrecession * spin_rads_ * spin, psi1d = kPrecession * spin_rads_ * spind;
    const double psi2 = spin_rads_ * spin, psi2d = spin_rads_ * spind;
    const double th = 0.5 * tilt_max_rad_ * (1.0 - std::cos(tilt_omega_ * tau));
    const double thd = 0.5 * tilt_max_rad_ * tilt_omega_ * std::sin(tilt_omega_ * tau);
    const Matrix3d r = start_.ned_from_body * detail::rot_z(psi1) * detail::rot_x(th) * detail::rot_z(psi2);
    // w = Rz(psi2)^T (Rx(th)^T psi1d e_z + thd e_x) + psi2d e_z
    const Vector3d u(thd, psi1d * std::sin(th), psi1d * std::cos(th));
    const double c = std::cos(psi2), s = std::sin(psi2);
    return at_rest(start_, r, Vector3d(u.x() * c + u.y() * s, -u.x() * s + u.y() * c, u.z() + psi2d));
  }

 private:
  static constexpr double kPrecession = 0.618033988749895;  // (sqrt 5 - 1) / 2
  Kin start_;
  detail::Ramp ramp_;
  double spin_rads_;
  double tilt_max_rad_;
  double tilt_omega_;
};

class DriveModel final : public Model {
 public:
  DriveModel(const DriveSegment& s, const Kin& start)
      : Model(s.duration_s), start_(start), step_(s.duration_s) {
    const Vector3d e = detail::euler_zyx(start.ned_from_body);
    psi0_ = e(0);
    th0_ = e(1);
    phi0_ = e(2);
    v0_ = start.v_ned_mps.norm();
    v1_ = s.speed_end_kmh / 3.6;
    dpsi_ = s.turn_deg * kDeg;
    dth_ = s.slope_deg * kDeg - th0_;
    // Position = integral of velocity: 4-point Gauss-Legendre per 10 ms cell, cached at the nodes.
    const auto cells = static_cast<std::size_t>(std::ceil(s.duration_s / kCell)) + 1;
    cum_.resize(cells + 1, Vector3d::Zero());
    for (std::size_t k = 0; k < cells; ++k) {
      const double a = static_cast<double>(k) * kCell;
      cum_[k + 1] = cum_[k] + integrate(a, a + kCell);
    }
  }
  [[nodiscard]] Kin at(double tau) const override {
    Kin k = start_;
    const double s = step_.value(tau);
    const double sd = step_.d1(tau);
    const double psi = psi0_ + dpsi_ * s;
    const double th = th0_ + dth_ * s;
    const double psid = dpsi_ * sd;
    const double thd = dth_ * sd;
    const double v = v0_ + (v1_ - v0_) * s;
    const double vd = (v1_ - v0_) * sd;
    k.ned_from_body = detail::from_euler_zyx(psi, th, phi0_);
    const double sp = std::sin(phi0_);
    const double cp = std::cos(phi0_);
    k.w_body_rads = Vector3d(-psid * std::sin(th), thd * cp + psid * std::cos(th) * sp,
                             -thd * sp + psid * std::cos(th) * cp);
    const Vector3d d = dir(psi, th);
    const Vector3d d_psi(-std::cos(th) * std::sin(psi), std::cos(th) * std::cos(psi), 0.0);
    const Vector3d d_th(-std::sin(th) * std::cos(psi), -std::sin(th) * std::sin(psi), -std::cos(th));
    k.v_ned_mps = v * d;
    k.a_ned_mps2 = vd * d + v * (psid * d_psi + thd * d_th);
    const double tc = std::clamp(tau, 0.0, duration_s());
    const auto cell = std::min(static_cast<std::size_t>(std::floor(tc / kCell)), cum_.size() - 2);
    const double a = static_cast<double>(cell) * kCell;
    k.p_ned_m = start_.p_ned_m + cum_[cell] + integrate(a, tc);
    return k;
  }

 private:
  static constexpr double kCell = 0.01;
  static Vector3d dir(double psi, double th) {
    return {std::cos(th) * std::cos(psi), std::cos(th) * std::sin(psi), -std::sin(th)};
  }
  [[nodiscard]] Vector3d velocity(double tau) const {
    const double s = step_.value(tau);
    return (v0_ + (v1_ - v0_) * s) * dir(psi0_ + dpsi_ * s, th0_ + dth_ * s);
  }
  [[nodiscard]] Vector3d integrate(double a, double b) const {
    static constexpr std::array<double, 4> x{-0.8611363115940526, -0.3399810435848563,
                                             0.3399810435848563, 0.8611363115940526};
    static constexpr std::array<double, 4> w{0.3478548451374538, 0.6521451548625461,
                                             0.6521451548625461, 0.3478548451374538};
    const double h = 0.5 * (b - a);
    const double m = 0.5 * (a + b);
    Vector3d sum = Vector3d::Zero();
    for (std::size_t i = 0; i < 4; ++i) sum += w[i] * velocity(m + h * x[i]);
    return h * sum;
  }
  Kin start_;
  detail::SmoothStep step_;
  double psi0_ = 0.0, th0_ = 0.0, phi0_ = 0.0, v0_ = 0.0, v1_ = 0.0, dpsi_ = 0.0, dth_ = 0.0;
  std::vector<Vector3d> cum_;
};

/// Normalised pulse shape: p (integral 1 over [0, T]), its integral P and double integral Q.
class Pulse {
 public:
  Pulse(PulseShape shape, double duration_s, const std::vector<std::array<double, 2>>& recorded)
      : shape_(shape), T_(duration_s) {
    if (shape_ == PulseShape::recorded) {
      const double t0 = recorded.front()[0];
      for (const auto& pt : recorded) {
        t_.push_back(pt[0] - t0);
        g_.push_back(pt[1]);
      }
      T_ = t_.back();
      c_.assign(t_.size(), 0.0);
      q_.assign(t_.size(), 0.0);
      for (std::size_t i = 0; i + 1 < t_.size(); ++i) {
        const double h = t_[i + 1] - t_[i];
        c_[i + 1] = c_[i] + 0.5 * h * (g_[i] + g_[i + 1]);
        q_[i + 1] = q_[i] + c_[i] * h + g_[i] * h * h / 2.0 + (g_[i + 1] - g_[i]) * h * h / 6.0;
      }
      area_ = c_.back();
      for (double gi : g_) peak_ = std::max(peak_, gi / area_);
    } else if (shape_ == PulseShape::haversine) {
      peak_ = 2.0 / T_;
    } else {
      peak_ = kPi / (2.0 * T_);
    }
  }
  [[nodiscard]] double duration_s() const { return T_; }
  [[nodiscard]] double peak() const { return peak_; }  ///< max of p
  /// p, P, Q at tau (tau clamped to [0, T]; beyond T: p = 0, P = 1, Q continues linearly).
  void eval(double tau, double& p, double& P, double& Q) const {
    if (tau >= T_) {
      eval_in(T_, p, P, Q);
      p = 0.0;
      Q += (tau - T_);
      P = 1.0;
      return;
    }
    eval_in(std::max(tau, 0.0), p, P, Q);
  }

 private:
  void eval_in(double tau, double& p, double& P, double& Q) const {
    const double T = T_;
    switch (shape_) {
      case PulseShape::haversine: {
        const double s = std::sin(kPi * tau / T);
        p = 2.0 / T * s * s;
        P = tau / T - std::sin(2.0 * kPi * tau / T) / (2.0 * kPi);
        Q = tau * tau / (2.0 * T) + T / (4.0 * kPi * kPi) * (std::cos(2.0 * kPi * tau / T) - 1.0);
        return;
      }
      case PulseShape::half_sine:
        p = kPi / (2.0 * T) * std::sin(kPi * tau / T);
        P = 0.5 * (1.0 - std::cos(kPi * tau / T));
        Q = 0.5 * tau - T / (2.0 * kPi) * std::sin(kPi * tau / T);
        return;
      case PulseShape::recorded: {
        std::size_t i = static_cast<std::size_t>(
            std::upper_bound(t_.begin(), t_.end(), tau) - t_.begin());
        i = std::clamp<std::size_t>(i, 1, t_.size() - 1) - 1;
        const double h = t_[i + 1] - t_[i];
        const double dt = tau - t_[i];
        const double slope = (g_[i + 1] - g_[i]) / h;
        p = (g_[i] + slope * dt) / area_;
        P = (c_[i] + g_[i] * dt + slope * dt * dt / 2.0) / area_;
        Q = (q_[i] + c_[i] * dt + g_[i] * dt * dt / 2.0 + slope * dt * dt * dt / 6.0) / area_;
        return;
      }
    }
  }
  PulseShape shape_;
  double T_;
  double peak_ = 0.0;
  double area_ = 1.0;
  std::vector<double> t_, g_, c_, q_;
};

class CrashModel final : public Model {
 public:
  CrashModel(const CrashSegment& s, const Kin& start, const Pulse& pulse, double delta_v_mps,
             double duration_s)
      : Model(duration_s), start_(start), pulse_(pulse), dv_(delta_v_mps),
        stop_s_(s.stop_s),
        rot_(s.rotation_s > 0.0 ? s.rotation_s : pulse.duration_s()),
        yaw_rad_(s.yaw_change_deg * kDeg), roll_rad_(s.roll_deg * kDeg) {
    const double pdof = s.pdof_deg * kDeg;
    u_body_ = -Vector3d(std::cos(pdof), std::sin(pdof), 0.0);
    u_ned_ = start.ned_from_body * u_body_;
  }
  [[nodiscard]] Kin at(double tau) const override {
    Kin k = start_;
    const double s = rot_.value(tau);
    const double sd = rot_.d1(tau);
    const double phi = roll_rad_ * s;
    const double psid = yaw_rad_ * sd;
    k.ned_from_body = start_.ned_from_body * detail::rot_z(yaw_rad_ * s) * detail::rot_x(phi);
    k.w_body_rads = Vector3d(roll_rad_ * sd, psid * std::sin(phi), psid * std::cos(phi));
    const double tp = pulse_.duration_s();
    double p = 0.0, P = 0.0, Q = 0.0;
    pulse_.eval(std::min(tau, tp), p, P, Q);
    k.crash_dv_body_mps = u_body_ * dv_ * P;
    if (tau <= tp) {
      k.v_ned_mps = start_.v_ned_mps + u_ned_ * dv_ * P;
      k.p_ned_m = start_.p_ned_m + start_.v_ned_mps * tau + u_ned_ * dv_ * Q;
      k.a_ned_mps2 = u_ned_ * dv_ * p;
      return k;
    }
    const Vector3d v1 = start_.v_ned_mps + u_ned_ * dv_;
    const Vector3d p1 = start_.p_ned_m + start_.v_ned_mps * tp + u_ned_ * dv_ * Q;
    const double t2 = tau - tp;
    if (stop_s_ > 0.0 && t2 < stop_s_) {
      const double x = kPi * t2 / stop_s_;
      k.v_ned_mps = v1 * 0.5 * (1.0 + std::cos(x));
      k.p_ned_m = p1 + v1 * (0.5 * t2 + stop_s_ / (2.0 * kPi) * std::sin(x));
      k.a_ned_mps2 = -v1 * (kPi / (2.0 * stop_s_)) * std::sin(x);
    } else if (stop_s_ > 0.0) {
      k.v_ned_mps.setZero();
      k.p_ned_m = p1 + v1 * 0.5 * stop_s_;
      k.a_ned_mps2.setZero();
    } else {  // no stop phase: keeps the residual velocity
      k.v_ned_mps = v1;
      k.p_ned_m = p1 + v1 * t2;
      k.a_ned_mps2.setZero();
    }
    return k;
  }
  [[nodiscard]] const Vector3d& u_ned() const { return u_ned_; }
  [[nodiscard]] const Vector3d& u_body() const { return u_body_; }

 private:
  Kin start_;
  Pulse pulse_;
  double dv_;
  double stop_s_;
  detail::SmoothStep rot_;
  double yaw_rad_;
  double roll_rad_;
  Vector3d u_body_ = Vector3d::Zero();
  Vector3d u_ned_ = Vector3d::Zero();
};

/// Translational vibration overlay (closed form: windowed sinusoids in NED).
class VibrationModel {
 public:
  explicit VibrationModel(const Vibration& v)
      : t0_(v.t_start_s), window_(v.t_end_s - v.t_start_s, v.ramp_s) {
    detail::Rng rng(v.seed, detail::Stream::vibration);
    const Vector3d wts = v.axis_weights_ned.cwiseAbs();
    auto direction = [&]() {
      Vector3d n(rng.normal(), rng.normal(), rng.normal());
      n = n.cwiseProduct(wts);
      const double len = n.norm();
      return len > 0.0 ? Vector3d(n / len) : Vector3d::UnitZ();
    };
    if (v.engine_accel_mps2 > 0.0 && v.engine_hz > 0.0) {
      comps_.push_back({2.0 * kPi * v.engine_hz, rng.uniform(0.0, 2.0 * kPi), v.engine_accel_mps2,
                        wts.norm() > 0.0 ? Vector3d(wts / wts.norm()) : Vector3d::UnitZ()});
    }
    const int n = std::max(0, v.road_components);
    if (n > 0 && v.road_accel_rms_mps2 > 0.0) {
      const double amp = v.road_accel_rms_mps2 * std::sqrt(2.0 / n);
      const double lo = std::log(std::max(v.road_band_low_hz, 0.1));
      const double hi = std::log(std::max(v.road_band_high_hz, v.road_band_low_hz + 0.1));
      for (int k = 0; k < n; ++k) {
        const double f = std::exp(rng.uniform(lo, hi));
        comps_.push_back({2.0 * kPi * f, rng.uniform(0.0, 2.0 * kPi), amp, direction()});
      }
    }
  }
  void add(double t_s, Kin& k) const {
    const double tau = t_s - t0_;
    if (tau <= 0.0 || tau >= window_.T) return;
    Vector3d d = Vector3d::Zero(), dd = Vector3d::Zero(), ddd = Vector3d::Zero();
    for (const Comp& c : comps_) {
      const double ph = c.omega * t_s + c.phase;
      d += -c.accel / (c.omega * c.omega) * std::sin(ph) * c.dir;
      dd += -c.accel / c.omega * std::cos(ph) * c.dir;
      ddd += c.accel * std::sin(ph) * c.dir;
    }
    const double w = window_.value(tau), w1 = window_.d1(tau), w2 = window_.d2(tau);
    k.p_ned_m += w * d;
    k.v_ned_mps += w1 * d + w * dd;
    k.a_ned_mps2 += w2 * d + 2.0 * w1 * dd + w * ddd;
  }

 private:
  struct Comp {
    double omega;
    double phase;
    double accel;
    Vector3d dir;
  };
  double t0_;
  detail::Ramp window_;
  std::vector<Comp> comps_;
};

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
