#pragma once
// Orientation from gravity and the magnetic field ("e-compass"), used to initialise the filter
// at the fixed point Madgwick's MARG objective converges to, so it does not spend ~10 s
// converging from the identity as in the thesis's Fig. 4.12.
// In F coordinates: up = accel / |accel| (specific force at rest points up), west = up x mag,
// north = west x up; nwu_from_f has rows (north, west, up).
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace bbx::fusion {

struct EcompassParams {
  /// Length of the static window at the start of the log [s].
  double window_s = 1.0;
  /// Largest |gyro| accepted in the window [rad/s] (0.1 rad/s = 5.7 deg/s): larger means the
  /// device was moving and the accelerometer is not measuring gravity alone.
  double max_gyro_rads = 0.1;
  /// Largest standard deviation of |accel| in the window, relative to its mean [-].
  double max_accel_norm_rel_std = 0.02;
  /// Smallest angle between accel and mag [deg]; near 0 or 180 (at a magnetic pole, or a
  /// disturbed field) heading is undefined.
  double min_accel_mag_angle_deg = 10.0;

  [[nodiscard]] std::vector<std::string> validate() const;
};

struct EcompassResult {
  Eigen::Quaterniond nwu_from_f = Eigen::Quaterniond::Identity();  ///< w >= 0
  Eigen::Vector3d mean_accel_in_f = Eigen::Vector3d::Zero();
  Eigen::Vector3d mean_mag_in_f = Eigen::Vector3d::Zero();
  std::size_t samples_used = 0;
  double max_gyro_rads = 0.0;            ///< largest |gyro| seen in the window
  double accel_norm_rel_std = 0.0;       ///< std(|accel|) / mean(|accel|)
  double accel_mag_angle_deg = 0.0;      ///< angle between mean accel and mean mag
};

/// Orientation from one accel and one mag vector in F. Throws std::invalid_argument if either is
/// zero or non-finite, or the two are parallel.
[[nodiscard]] Eigen::Quaterniond ecompass_nwu_from_f(const Eigen::Vector3d& accel_in_f,
                                                     const Eigen::Vector3d& mag_in_f);

/// Means over the window of aligned samples (already in F), with the static checks of params.
/// Throws std::runtime_error naming the failed check and its figure.
[[nodiscard]] EcompassResult ecompass_init(std::span<const Eigen::Vector3d> accel_in_f,
                                           std::span<const Eigen::Vector3d> gyro_in_f_rads,
                                           std::span<const Eigen::Vector3d> mag_in_f,
                                           const EcompassParams& params);

}  // namespace bbx::fusion
