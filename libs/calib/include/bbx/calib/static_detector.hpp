#pragma once
// Static-interval detection in a capture (issue 4, gyroscope and accelerometer): a moving
// variance of the gyro and accel signals is compared against the quietest window of the same
// capture, as imu_tk does with its initial static interval, so no manual cutting is needed.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace bbx::calib {

struct StaticDetectorParams {
  /// Half width of the moving window in samples (window = 2*half+1; 25 -> 0.51 s at 100 Hz).
  std::size_t half_window_samples = 25;
  /// A sample is static when its window variance is at most this factor times the quietest
  /// window's variance (per sensor). Raise to accept more vibration, lower to be stricter.
  double threshold_factor = 6.0;
  /// Variance floors (sum over the three axes) below which a window is always static, so a
  /// capture quantised to a few counts does not make every window "moving".
  double gyro_variance_floor_rads2 = 1.0e-6;   ///< (0.057 dps)^2 summed over axes
  double accel_variance_floor_mps4 = 1.0e-4;   ///< (1 mg)^2 summed over axes, approx.
  /// Shortest static interval kept, in samples (100 -> 1 s at 100 Hz).
  std::size_t min_interval_samples = 100;
  /// Samples dropped at each end of an interval (transition blur of the moving window).
  std::size_t trim_samples = 10;
  [[nodiscard]] std::vector<std::string> validate() const;
};

struct StaticInterval {
  std::size_t begin = 0;  ///< first sample index (into the input span)
  std::size_t end = 0;    ///< one past the last sample
  Eigen::Vector3d accel_mean_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_mean_rads = Eigen::Vector3d::Zero();
  [[nodiscard]] std::size_t size() const { return end - begin; }
};

struct StaticDetection {
  std::vector<StaticInterval> intervals;
  std::vector<bool> is_static;          ///< per input sample (before trimming/min length)
  double quiet_gyro_variance_rads2 = 0.0;
  double quiet_accel_variance_mps4 = 0.0;
  double gyro_threshold_rads2 = 0.0;
  double accel_threshold_mps4 = 0.0;
  std::size_t moving_samples = 0;       ///< samples flagged as moving
};

/// Detects static intervals. gyro_rads and accel_mps2 must have the same length. Throws
/// std::invalid_argument on mismatched lengths or invalid params.
[[nodiscard]] StaticDetection detect_static_intervals(std::span<const Eigen::Vector3d> gyro_rads,
                                                      std::span<const Eigen::Vector3d> accel_mps2,
                                                      const StaticDetectorParams& params = {});

}  // namespace bbx::calib
