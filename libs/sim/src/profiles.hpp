#pragma once
// Internal smooth time profiles shared by the segment models.
#include <algorithm>
#include <cmath>
#include <numbers>

namespace bbx::sim::detail {

inline constexpr double kPi = std::numbers::pi;

/// Envelope over [0, T] rising and falling with raised-cosine ramps of length r (<= T/2):
/// value (0..1), first and second derivative, and its integral from 0.
struct Ramp {
  double T = 0.0;
  double r = 0.0;
  Ramp(double total, double ramp) : T(total), r(std::clamp(ramp, 0.0, 0.5 * total)) {}

  [[nodiscard]] double value(double tau) const {
    if (tau < 0.0 || tau > T) return 0.0;
    if (r <= 0.0) return 1.0;
    if (tau < r) return 0.5 * (1.0 - std::cos(kPi * tau / r));
    if (tau > T - r) return 0.5 * (1.0 - std::cos(kPi * (T - tau) / r));
    return 1.0;
  }
  [[nodiscard]] double d1(double tau) const {
    if (r <= 0.0 || tau <= 0.0 || tau >= T) return 0.0;
    if (tau < r) return 0.5 * kPi / r * std::sin(kPi * tau / r);
    if (tau > T - r) return -0.5 * kPi / r * std::sin(kPi * (T - tau) / r);
    return 0.0;
  }
  [[nodiscard]] double d2(double tau) const {
    if (r <= 0.0 || tau <= 0.0 || tau >= T) return 0.0;
    if (tau < r) return 0.5 * kPi * kPi / (r * r) * std::cos(kPi * tau / r);
    if (tau > T - r) return 0.5 * kPi * kPi / (r * r) * std::cos(kPi * (T - tau) / r);
    return 0.0;
  }
  [[nodiscard]] double integral(double tau) const {
    tau = std::clamp(tau, 0.0, T);
    if (r <= 0.0) return tau;
    auto rise = [this](double x) { return 0.5 * x - r / (2.0 * kPi) * std::sin(kPi * x / r); };
    if (tau < r) return rise(tau);
    if (tau > T - r) return (T - r) - rise(T - tau);
    return 0.5 * r + (tau - r);
  }
};

/// Smooth step over [0, T]: 0 -> 1 with zero slope at both ends (raised cosine); 1 after T.
struct SmoothStep {
  double T = 0.0;
  explicit SmoothStep(double total) : T(total) {}
  [[nodiscard]] double value(double tau) const {
    if (T <= 0.0 || tau >= T) return 1.0;
    if (tau <= 0.0) return 0.0;
    return 0.5 * (1.0 - std::cos(kPi * tau / T));
  }
  [[nodiscard]] double d1(double tau) const {
    if (T <= 0.0 || tau <= 0.0 || tau >= T) return 0.0;
    return 0.5 * kPi / T * std::sin(kPi * tau / T);
  }
};

}  // namespace bbx::sim::detail
