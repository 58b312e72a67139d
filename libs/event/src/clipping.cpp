// Pulse models: haversine A sin^2(pi u) and half-sine A sin(pi u), u = (t - ts) / T in [0, 1].
// For each shape the start ts and duration T are searched on a 1 ms grid and A solved by linear
// least squares on the unclipped samples around the clipped run (shoulders and the quiet samples
// next to them, which pin ts and T); a fit must reach at least the recorded level on every clipped
// sample. The estimate is the best fit; the upper bound the largest excess of either shape's best
// fit over the recorded samples, times (1 + margin).
#include "clipping.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

namespace bbx::event::detail {

namespace {

constexpr double kPi = std::numbers::pi;

double shape(int kind, double u) {
  if (u <= 0.0 || u >= 1.0) return 0.0;
  const double s = std::sin(kPi * u);
  return kind == 0 ? s * s : s;
}

struct Fit {
  double sse = std::numeric_limits<double>::infinity();
  double a = 0.0, ts = 0.0, T = 0.0;
  int kind = 0;
  std::size_t shoulders = 0;
};

/// Best fit of one shape to y[i0..i1] (times i * dt) with clipped samples as constraints.
Fit fit_shape(int kind, const std::vector<double>& y, const std::vector<bool>& clip, std::size_t i0,
              std::size_t i1, std::size_t c0, std::size_t c1, double dt) {
  // clip[] here marks every sample that is not a clean shoulder (clipped or next to a clipped one).
  Fit best;
  best.kind = kind;
  const double sign = y[c0] >= 0.0 ? 1.0 : -1.0;
  const double step = 0.001;
  const double t_c0 = static_cast<double>(c0) * dt, t_c1 = static_cast<double>(c1) * dt;
  const double ts_lo = static_cast<double>(i0) * dt - dt, ts_hi = t_c0;
  const double t_min = t_c1 - t_c0 + dt, t_max = static_cast<double>(i1 - i0 + 2) * dt + 0.2;
  for (double ts = ts_lo; ts <= ts_hi; ts += step) {
    for (double T = std::max(t_min, t_c1 + 0.5 * dt - ts); T <= t_max; T += step) {
      double sy = 0.0, ss = 0.0;
      std::size_t shoulders = 0;
      for (std::size_t i = i0; i <= i1; ++i) {
        if (clip[i]) continue;
        const double s = shape(kind, (static_cast<double>(i) * dt - ts) / T);
        sy += s * sign * y[i];
        ss += s * s;
        if (s > 0.0) ++shoulders;
      }
      if (shoulders < 2 || ss <= 0.0) continue;
      const double a = sy / ss;
      bool reaches = true;
      for (std::size_t i = i0; i <= i1 && reaches; ++i)
        if (clip[i] && a * shape(kind, (static_cast<double>(i) * dt - ts) / T) < sign * y[i]) reaches = false;
      if (!reaches) continue;
      double sse = 0.0;
      for (std::size_t i = i0; i <= i1; ++i) {
        if (clip[i]) continue;
        const double r = sign * y[i] - a * shape(kind, (static_cast<double>(i) * dt - ts) / T);
        sse += r * r;
      }
      if (sse < best.sse) best = {sse, a, ts, T, kind, shoulders};
    }
  }
  return best;
}

}  // namespace

Reconstruction reconstruct(const std::vector<Eigen::Vector3d>& a_mpu,
                           const std::vector<std::array<bool, 3>>& near_fs, double dt_s,
                           double margin, std::size_t guard) {
  Reconstruction r;
  r.estimate_mpu = a_mpu;
  r.upper_mpu = a_mpu;
  const std::size_t n = a_mpu.size();
  for (std::size_t k = 0; k < n; ++k) {
    if (near_fs[k][0] || near_fs[k][1] || near_fs[k][2]) {
      ++r.clipped_samples;
      if (!r.first_clipped) r.first_clipped = k;
    }
  }
  r.clipped = r.clipped_samples > 0;
  std::vector<std::string> models;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    std::vector<double> y(n);
    std::vector<bool> clip(n);
    for (std::size_t k = 0; k < n; ++k) {
      y[k] = a_mpu[k](static_cast<Eigen::Index>(axis));
      clip[k] = near_fs[k][axis];
    }
    std::size_t k = 0;
    while (k < n) {
      if (!clip[k]) {
        ++k;
        continue;
      }
      // One clipped run [c0, c1] (short unclipped dips of one sample are part of it).
      const std::size_t c0 = k;
      std::size_t c1 = k;
      while (c1 + 1 < n && (clip[c1 + 1] || (c1 + 2 < n && clip[c1 + 2]))) ++c1;
      k = c1 + 1;
      const double sign = y[c0] >= 0.0 ? 1.0 : -1.0;
      // The lobe: same sign around the run, then two quiet samples each side.
      std::size_t i0 = c0, i1 = c1;
      while (i0 > 0 && sign * y[i0 - 1] > 0.0) --i0;
      while (i1 + 1 < n && sign * y[i1 + 1] > 0.0) ++i1;
      i0 = i0 >= 2 + guard ? i0 - 2 - guard : 0;
      i1 = std::min(n - 1, i1 + 2 + guard);
      // Samples within `guard` of the run went through the filter with the clipped input: they
      // are constraints (the model reaches them), not shoulders.
      std::vector<bool> held = clip;
      for (std::size_t i = (c0 > guard ? c0 - guard : 0); i <= std::min(n - 1, c1 + guard); ++i) held[i] = true;
      Fit best;
      double upper_excess = 0.0;
      for (int kind = 0; kind < 2; ++kind) {
        const Fit f = fit_shape(kind, y, held, i0, i1, c0, c1, dt_s);
        if (!std::isfinite(f.sse)) continue;
        double excess = 0.0;
        for (std::size_t i = i0; i <= i1; ++i)
          if (held[i]) excess += std::max(0.0, f.a * shape(kind, (static_cast<double>(i) * dt_s - f.ts) / f.T) - sign * y[i]);
        upper_excess = std::max(upper_excess, excess);
        if (f.sse < best.sse) best = f;
      }
      if (!std::isfinite(best.sse)) {
        r.fit_failed = true;
        models.push_back(fmt::format("axis {}: no pulse model fits the shoulders", "xyz"[axis]));
        continue;
      }
      double best_excess = 0.0;
      std::vector<double> add(n, 0.0);
      for (std::size_t i = i0; i <= i1; ++i) {
        if (!held[i]) continue;
        add[i] = std::max(0.0, best.a * shape(best.kind, (static_cast<double>(i) * dt_s - best.ts) / best.T) - sign * y[i]);
        best_excess += add[i];
      }
      const double up_scale = best_excess > 0.0 ? upper_excess * (1.0 + margin) / best_excess : 0.0;
      for (std::size_t i = i0; i <= i1; ++i) {
        const auto ax = static_cast<Eigen::Index>(axis);
        r.estimate_mpu[i](ax) += sign * add[i];
        r.upper_mpu[i](ax) += sign * add[i] * up_scale;
      }
      models.push_back(fmt::format("axis {}: {} fit (peak {:.1f} g, {:.0f} ms) to {} shoulder samples",
                                   "xyz"[axis], best.kind == 0 ? "haversine" : "half-sine",
                                   best.a / 9.80665, best.T * 1000.0, best.shoulders));
    }
  }
  for (const auto& m : models) r.model += (r.model.empty() ? "" : "; ") + m;
  return r;
}

}  // namespace bbx::event::detail
