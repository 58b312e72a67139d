#pragma once
// Offline orientation of a whole log (or a chunk of it): alignment, optional e-compass
// initialisation, then the chosen filter (the seed's streaming Madgwick, Mahony, or bbx's own
// filter online or offline; docs/fusion.md), one output per input sample.
// Calibration is NOT applied here: the caller passes calibrated samples (bbx::calib applies a
// calibration file; libs/fusion does not depend on libs/calib).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <bbx/fusion/ecompass.hpp>
#include <bbx/fusion/euler.hpp>
#include <bbx/fusion/bbx_ahrs.hpp>
#include <bbx/fusion/madgwick.hpp>
#include <bbx/fusion/mahony.hpp>
#include <bbx/fusion/remap.hpp>
#include <bbx/fusion/sample_period.hpp>
#include <bbx/imu/sample.hpp>

namespace bbx::fusion {

enum class FusionMode { imu, marg };
enum class InitMode {
  identity,  ///< MATLAB class default [1 0 0 0]; reproduces the thesis's scripts
  ecompass,  ///< from accel + mag over the first static window (EcompassParams)
};

enum class FilterKind {
  madgwick,     ///< the seed's filter, bit-exact with the MATLAB class (library default)
  mahony,       ///< Mahony 2008 explicit complementary filter (mahony.hpp)
  bbx,          ///< bbx's own filter, online (bbx_ahrs.hpp); bbx-fuse's default
  bbx_offline,  ///< the same, forward-backward over the whole log (filter_runs.hpp)
};
/// "madgwick", "mahony", "bbx", "bbx-offline" (the CLI's spelling).
[[nodiscard]] const char* filter_name(FilterKind kind);

struct FuseParams {
  FusionMode mode = FusionMode::marg;
  /// Which filter runs. Everything but madgwick needs SI input (m/s^2, uT): its gates and
  /// rest thresholds are physical.
  FilterKind filter = FilterKind::madgwick;
  MadgwickParams madgwick;
  MahonyParams mahony;
  BbxAhrsParams bbx;
  InitMode init = InitMode::identity;
  EcompassParams ecompass;
  Alignment alignment = Alignment::seed();
  /// Overrides the period estimated from t_s [s].
  std::optional<double> sample_period_s;
  /// Continue from a previous chunk's final state (overrides `init`). With the same sample
  /// period, processing a log in chunks gives bit-identical results to one pass. Madgwick only.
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
  MadgwickState initial_state;  ///< the attitude the filter started from (all filters)
  MadgwickState final_state;    ///< the last output attitude (all filters)
  std::size_t skipped_zero_accel = 0;
  std::size_t skipped_zero_mag = 0;
  std::size_t updates = 0;  ///< samples that updated the state (0 is an error: NoUpdate)
};

/// The filter state became non-finite (the message names the sample); nothing is trustworthy.
struct NonFiniteState : std::runtime_error {
  using std::runtime_error::runtime_error;
};
/// No sample updated the filter (all skipped): the output would be the initial state only.
struct NoUpdate : std::runtime_error {
  using std::runtime_error::runtime_error;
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

/// A log handed over a block at a time, in order: each call returns the next samples (as for
/// fuse(): calibrated), an empty span at the end. A block stays valid until the next call.
using SampleBlocks = std::function<std::span<const imu::ImuSample>()>;

/// Block form of the streaming fuse(): the same numbers, outputs and errors as fuse() over the
/// blocks' concatenation, without the log held whole (bbx_offline excepted: its forward-backward
/// pass gathers the log). The period cannot be estimated from a stream: params.sample_period_s
/// is required (std::invalid_argument otherwise; estimate it from the t_s column). A block is
/// checked for impossible samples before any of it updates the filter, so an error can come
/// after outputs of earlier blocks were handed to `sink`.
[[nodiscard]] FusionResult fuse_blocks(const SampleBlocks& blocks, const FuseParams& params,
                                       const OrientationSink& sink);

}  // namespace bbx::fusion
