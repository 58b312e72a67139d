#pragma once
// Offline orientation of a whole log (or a chunk of it): alignment, optional e-compass
// initialisation, then the streaming Madgwick filter, one output per input sample.
// Calibration is NOT applied here: the caller passes calibrated samples (bbx::calib applies a
// calibration file; libs/fusion does not depend on libs/calib).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <bbx/fusion/ecompass.hpp>
#include <bbx/fusion/euler.hpp>
#include <bbx/fusion/madgwick.hpp>
#include <bbx/fusion/remap.hpp>
#include <bbx/fusion/sample_period.hpp>
#include <bbx/imu/sample.hpp>

namespace bbx::fusion {

enum class FusionMode { imu, marg };
enum class InitMode {
  identity,  ///< MATLAB class default [1 0 0 0]; reproduces the thesis's scripts
  ecompass,  ///< from accel + mag over the first static window (EcompassParams)
};

struct FuseParams {
  FusionMode mode = FusionMode::marg;
  MadgwickParams madgwick;
  InitMode init = InitMode::identity;
  EcompassParams ecompass;
  Alignment alignment = Alignment::seed();
  /// Overrides the period estimated from t_s [s].
  std::optional<double> sample_period_s;
  /// Continue from a previous chunk's final state (overrides `init`). With the same sample
  /// period, processing a log in chunks gives bit-identical results to one pass.
  std::optional<MadgwickState> resume_from;

  [[nodiscard]] std::vector<std::string> validate() const;
};

struct OrientationSample {
  std::uint32_t index = 0;
  double t_s = 0.0;
  Eigen::Quaterniond nwu_from_f = Eigen::Quaterniond::Identity();
  EulerZyxDeg euler;
  UpdateOutcome outcome = UpdateOutcome::updated;
};

struct FusionResult {
  std::vector<OrientationSample> samples;
  double sample_period_s = 0.0;
  std::optional<SamplePeriodEstimate> period_estimate;  ///< empty if the period was given
  std::optional<EcompassResult> ecompass;               ///< set with InitMode::ecompass
  MadgwickState initial_state;
  MadgwickState final_state;
  std::size_t skipped_zero_accel = 0;
  std::size_t skipped_zero_mag = 0;
};

/// Throws std::invalid_argument for invalid params or input (non-finite values, with the sample
/// index), std::runtime_error if the e-compass window fails its static checks.
[[nodiscard]] FusionResult fuse(std::span<const imu::ImuSample> samples,
                                const FuseParams& params);

/// Receives each output sample, in input order.
using OrientationSink = std::function<void(const OrientationSample&)>;

/// Streaming form of fuse(): hands each output sample to `sink` instead of storing it
/// (`samples` of the result stays empty), so a long log is not held twice in memory. Same
/// numbers, same errors.
[[nodiscard]] FusionResult fuse(std::span<const imu::ImuSample> samples,
                                const FuseParams& params, const OrientationSink& sink);

}  // namespace bbx::fusion
