#pragma once
// Gyroscope bias (thesis 2.10): the mean of a static capture, with a check that the capture
// really was static, or the mean over the static intervals found in a longer capture.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <bbx/calib/fit_report.hpp>
#include <bbx/calib/static_detector.hpp>

namespace bbx::calib {

struct GyroBiasParams {
  /// Fewest samples accepted (the thesis used 1000; 100 is 1 s at 100 Hz).
  std::size_t min_samples = 100;
  /// Largest per-axis standard deviation of a static capture. The MPU-9250 total RMS noise is
  /// 0.1 dps (product specification, Table 1); 5x that means motion or vibration.
  double max_std_dps = 0.5;
  /// Largest fraction of samples the static detector may flag as moving (0: none allowed).
  double max_moving_fraction = 0.0;
  StaticDetectorParams detector{};
  [[nodiscard]] std::vector<std::string> validate() const;
};

struct GyroBiasResult {
  Eigen::Vector3d bias_rads = Eigen::Vector3d::Zero();
  Eigen::Vector3d std_rads = Eigen::Vector3d::Zero();  ///< per-axis sample standard deviation
  std::size_t samples_used = 0;
  FitReport report;
};

/// Bias = mean of the whole capture, which is supposed to be static (thesis 2.10). accel_mps2 is
/// used only to detect motion and may be empty (then only the gyro signal is checked).
/// Throws std::invalid_argument on invalid params or mismatched lengths.
[[nodiscard]] GyroBiasResult fit_gyro_bias(std::span<const Eigen::Vector3d> gyro_rads,
                                           std::span<const Eigen::Vector3d> accel_mps2,
                                           const GyroBiasParams& params = {});

/// Bias = mean over all static intervals detected in a longer capture (motion allowed).
[[nodiscard]] GyroBiasResult fit_gyro_bias_static_intervals(
    std::span<const Eigen::Vector3d> gyro_rads, std::span<const Eigen::Vector3d> accel_mps2,
    const GyroBiasParams& params = {});

}  // namespace bbx::calib
