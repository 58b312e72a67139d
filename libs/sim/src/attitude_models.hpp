#pragma once
// Internal to libs/sim: segment models that only turn the body in place (pose, rotation, random
// rotation, tumble); docs/scenarios.md "Segments".
#include <cmath>
#include <vector>

#include <bbx/sim/scenario.hpp>

#include "profiles.hpp"
#include "random.hpp"
#include "rotation.hpp"
#include "segment_model.hpp"

namespace bbx::sim::detail {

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

}  // namespace bbx::sim::detail
