#pragma once
// Internal to libs/sim: segment models of a driving vehicle (drive, crash pulse and crash) and the
// vibration added on top of any segment; docs/scenarios.md "Segments".
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <bbx/imu/units.hpp>
#include <bbx/sim/scenario.hpp>

#include "profiles.hpp"
#include "random.hpp"
#include "rotation.hpp"
#include "segment_model.hpp"

namespace bbx::sim::detail {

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

}  // namespace bbx::sim::detail
