#pragma once
// Internal: clipped accelerometer axes in an event span, reconstructed from a pulse model fitted to
// the unclipped shoulders (docs/bbx-event.md "Clipping").
#include <string>
#include <vector>

#include "series.hpp"

namespace bbx::event::detail {

struct Reconstruction {
  /// Kinematic acceleration in the MPU frame over [k0, k1]: estimate and upper bound. Unclipped
  /// samples are the recorded ones in both.
  std::vector<Eigen::Vector3d> estimate_mpu, upper_mpu;
  bool clipped = false;
  std::size_t clipped_samples = 0;
  std::optional<std::size_t> first_clipped;
  std::string model;  ///< e.g. "haversine fit to 6 shoulder samples (axis x)"
  bool fit_failed = false;
};

/// a_mpu: recorded kinematic acceleration (specific force + gravity) over [k0, k1]; near_fs the
/// per-axis full-scale flags of the same samples; guard: samples each side of a clipped run that
/// the low-pass filter mixed with it (constraints, not shoulders).
[[nodiscard]] Reconstruction reconstruct(const std::vector<Eigen::Vector3d>& a_mpu,
                                         const std::vector<std::array<bool, 3>>& near_fs,
                                         double dt_s, double margin, std::size_t guard);

}  // namespace bbx::event::detail
