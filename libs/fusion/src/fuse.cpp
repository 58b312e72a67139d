#include <bbx/fusion/fuse.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include <bbx/calib/sample_limits.hpp>
#include <bbx/fusion/filter_runs.hpp>
#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>

namespace bbx::fusion {

const char* filter_name(FilterKind kind) {
  switch (kind) {
    case FilterKind::madgwick: return "madgwick";
    case FilterKind::mahony: return "mahony";
    case FilterKind::bbx: return "bbx";
    case FilterKind::bbx_offline: return "bbx-offline";
  }
  return "?";
}

namespace {

std::string sample_name(std::size_t k, const imu::ImuSample& s) {
  return fmt::format("sample {} (index {}, line {})", k, s.index, s.line);
}

}  // namespace

std::vector<std::string> FuseParams::validate() const {
  std::vector<std::string> reasons;
  switch (filter) {
    case FilterKind::madgwick: reasons = madgwick.validate(); break;
    case FilterKind::mahony: reasons = mahony.validate(); break;
    case FilterKind::bbx:
    case FilterKind::bbx_offline: reasons = bbx.validate(); break;
  }
  if (resume_from && filter != FilterKind::madgwick)
    reasons.push_back("resume_from: only the Madgwick filter can resume from a saved state");
  for (auto& r : alignment.validate()) reasons.push_back("alignment: " + r);
  if (init == InitMode::ecompass && !resume_from)
    for (auto& r : ecompass.validate()) reasons.push_back(r);
  if (sample_period_s && (!std::isfinite(*sample_period_s) || *sample_period_s <= 0.0 ||
                          *sample_period_s > 10.0))
    reasons.push_back(fmt::format("sample_period_s = {}: must be in (0, 10] s", *sample_period_s));
  if (init == InitMode::ecompass && mode == FusionMode::imu && !resume_from)
    reasons.push_back("init ecompass needs the magnetometer: use it with the MARG mode");
  if (resume_from && (!resume_from->nwu_from_f.coeffs().allFinite() ||
                      std::abs(resume_from->nwu_from_f.norm() - 1.0) > 1e-6))
    reasons.push_back("resume_from: quaternion is not finite or not of unit norm (1e-6)");
  return reasons;
}

namespace {

// The log as the filters see it: the source's blocks in order, each checked for impossible
// samples before any of it is used (an error names the sample by its place in the whole log,
// the same check and message as fuse() of the whole log); the e-compass window can be read
// ahead, and is then handed out again first.
class BlockCursor {
 public:
  BlockCursor(const SampleBlocks& source, bool marg, bool checked)
      : source_(source), marg_(marg), checked_(checked) {}

  std::span<const imu::ImuSample> next() {
    if (!head_.empty() && !head_replayed_) {
      head_replayed_ = true;
      return head_;
    }
    if (!pending_.empty()) return std::exchange(pending_, {});
    return ended_ ? std::span<const imu::ImuSample>{} : fetch();
  }

  // The first `m` samples of the log (all of it if shorter), read ahead of next(); copied only
  // when they span blocks (a fetch ends the previous block's life).
  std::span<const imu::ImuSample> head(std::size_t m) {
    pending_ = fetch();
    while (head_.size() + pending_.size() < m && !ended_) {
      head_.insert(head_.end(), pending_.begin(), pending_.end());
      pending_ = fetch();
    }
    if (head_.empty()) return pending_.first(std::min(m, pending_.size()));
    const std::size_t take = std::min(m - head_.size(), pending_.size());
    head_.insert(head_.end(), pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(take));
    pending_ = pending_.subspan(take);
    return head_;
  }

  [[nodiscard]] std::size_t fetched() const { return fetched_; }

 private:
  std::span<const imu::ImuSample> fetch() {
    const auto block = source_();
    ended_ = block.empty();
    for (std::size_t i = 0; i < block.size() && !checked_; ++i)
      if (const auto why = calib::impossible_sample(block[i], marg_))
        throw std::invalid_argument(*why + " " + sample_name(fetched_ + i, block[i]));
    fetched_ += block.size();
    return block;
  }

  const SampleBlocks& source_;
  bool marg_;
  bool checked_;
  bool ended_ = false;
  bool head_replayed_ = false;
  std::size_t fetched_ = 0;
  std::vector<imu::ImuSample> head_;          // the e-compass window, when it spans blocks
  std::span<const imu::ImuSample> pending_;  // the rest of the last block head() fetched
};

// bbx-offline: the whole run first (the forward-backward form needs all of it), then the sink.
void run_offline_filter(std::span<const imu::ImuSample> samples, const FuseParams& params,
                        const std::optional<Eigen::Quaterniond>& given, FusionResult& result,
                        const OrientationSink& sink) {
  const std::size_t n = samples.size();
  std::vector<Eigen::Vector3d> gyro(n), accel(n), mag;
  if (params.mode == FusionMode::marg) mag.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    gyro[k] = params.alignment.f_from_mpu * samples[k].gyro_rads;
    accel[k] = params.alignment.f_from_mpu * samples[k].accel_mps2;
    if (!mag.empty()) mag[k] = params.alignment.f_from_mag * samples[k].mag_uT;
  }
  const Orientations q = run_bbx_offline(AlignedInputs{gyro, accel, mag}, params.bbx, result.sample_period_s, given);
  OrientationSample out;
  for (std::size_t k = 0; k < n; ++k) {
    // The same rule as the online filters: a non-finite state names its sample.
    if (!q[k].coeffs().allFinite())
      throw NonFiniteState("the orientation became non-finite at " + sample_name(k, samples[k]));
    ++result.updates;
    out.index = samples[k].index;
    out.t_s = samples[k].t_s;
    out.nwu_from_f = q[k];
    out.euler = euler_zyx_deg(q[k]);
    out.outcome = UpdateOutcome::updated;
    sink(out);
  }
  if (n > 0) {
    result.initial_state.nwu_from_f = q.front();
    result.final_state.nwu_from_f = q.back();
  }
}

// The online filters (Madgwick, Mahony, bbx): one update per sample straight into the sink, no
// per-sample arrays (a long log is not held twice). step(gyro, accel, mag) updates the filter and
// returns the outcome; state() is its orientation after the update. With initial_is_first_output
// the first output is reported as the initial state (bbx initialises itself from the first sample).
template <class Step, class State>
void run_online_filter(BlockCursor& blocks, const FuseParams& params, FusionResult& result,
                       const OrientationSink& sink, Step step, State state,
                       bool initial_is_first_output) {
  const Eigen::Matrix3d& f_from_mpu = params.alignment.f_from_mpu;
  const Eigen::Matrix3d& f_from_mag = params.alignment.f_from_mag;
  const bool marg = params.mode == FusionMode::marg;
  OrientationSample out;
  std::size_t k = 0;
  for (auto block = blocks.next(); !block.empty(); block = blocks.next()) {
    for (const auto& s : block) {
      const Eigen::Vector3d mag = marg ? Eigen::Vector3d(f_from_mag * s.mag_uT) : Eigen::Vector3d::Zero();
      const UpdateOutcome outcome = step(Eigen::Vector3d(f_from_mpu * s.gyro_rads),
                                         Eigen::Vector3d(f_from_mpu * s.accel_mps2), mag);
      if (outcome == UpdateOutcome::skipped_zero_accel) ++result.skipped_zero_accel;
      if (outcome == UpdateOutcome::skipped_zero_mag) ++result.skipped_zero_mag;
      out.nwu_from_f = state();
      // Every filter passes here: a non-finite state is an error naming the sample, never a
      // `nan` in the output.
      if (!out.nwu_from_f.coeffs().allFinite())
        throw NonFiniteState("the orientation became non-finite at " + sample_name(k, s));
      if (outcome == UpdateOutcome::updated) ++result.updates;
      if (k == 0 && initial_is_first_output) result.initial_state.nwu_from_f = out.nwu_from_f;
      out.index = s.index;
      out.t_s = s.t_s;
      out.euler = euler_zyx_deg(out.nwu_from_f);
      out.outcome = outcome;
      sink(out);
      ++k;
    }
  }
  if (k > 0) result.final_state.nwu_from_f = out.nwu_from_f;
}

// Mahony and bbx: update(gyro, accel, mag, marg) on every sample (their own rules decide what
// a sample corrects); the first output is the initial state.
template <class Filter>
void run_always_updating(Filter& filter, BlockCursor& blocks, const FuseParams& params,
                         FusionResult& result, const OrientationSink& sink) {
  const bool marg = params.mode == FusionMode::marg;
  run_online_filter(blocks, params, result, sink,
      [&](const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel, const Eigen::Vector3d& mag) {
        (void)filter.update(gyro, accel, mag, marg);
        return UpdateOutcome::updated;
      },
      [&] { return filter.state().nwu_from_f; }, true);
}

void throw_if_invalid(const FuseParams& params) {
  if (const auto reasons = params.validate(); !reasons.empty()) {
    std::string text = "invalid fusion parameters:";
    for (const auto& r : reasons) text += " " + r + ";";
    throw std::invalid_argument(text);
  }
}

// The one run behind fuse() and fuse_blocks(): params valid, the period given; `whole` is the
// log when the caller holds it (bbx-offline then uses it in place).
FusionResult run_fusion(BlockCursor& blocks, std::optional<std::span<const imu::ImuSample>> whole,
                        const FuseParams& params, const OrientationSink& sink) {
  const bool marg = params.mode == FusionMode::marg;
  // Alignment: the only place axes are remapped (docs/conventions.md).
  const Eigen::Matrix3d& f_from_mpu = params.alignment.f_from_mpu;
  const Eigen::Matrix3d& f_from_mag = params.alignment.f_from_mag;

  FusionResult result;
  result.sample_period_s = *params.sample_period_s;
  MadgwickState initial;
  if (params.resume_from) {
    initial = *params.resume_from;  // used as is: renormalising would break bit-exact chunking
  } else if (params.init == InitMode::ecompass) {
    const double window = std::round(params.ecompass.window_s / result.sample_period_s);
    const auto head = blocks.head(static_cast<std::size_t>(std::max(1.0, window)));
    std::vector<Eigen::Vector3d> accel(head.size()), gyro(head.size()), mag(head.size());
    for (std::size_t k = 0; k < head.size(); ++k) {
      accel[k] = f_from_mpu * head[k].accel_mps2;
      gyro[k] = f_from_mpu * head[k].gyro_rads;
      mag[k] = f_from_mag * head[k].mag_uT;
    }
    result.ecompass = ecompass_init(accel, gyro, mag, params.ecompass);
    initial.nwu_from_f = result.ecompass->nwu_from_f;
  }
  result.initial_state = initial;

  const double dt = result.sample_period_s;
  // bbx initialises itself from the first sample unless an e-compass window was asked for.
  std::optional<Eigen::Quaterniond> given;
  if (result.ecompass) given = initial.nwu_from_f;
  switch (params.filter) {
    case FilterKind::madgwick: {
      Madgwick filter(params.madgwick, dt, initial);
      run_online_filter(blocks, params, result, sink,
          [&](const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel, const Eigen::Vector3d& mag) {
            return marg ? filter.update_marg(gyro, accel, mag) : filter.update_imu(gyro, accel);
          },
          [&] { return filter.state().nwu_from_f; }, false);
      result.final_state = filter.state();
      break;
    }
    case FilterKind::mahony: {
      Mahony filter(params.mahony, dt, MahonyState{initial.nwu_from_f, Eigen::Vector3d::Zero()});
      run_always_updating(filter, blocks, params, result, sink);
      break;
    }
    case FilterKind::bbx: {
      BbxAhrsState start;
      if (given) {
        start.nwu_from_f = *given;
        start.initialised = true;
      }
      BbxAhrs filter(params.bbx, dt, start);
      run_always_updating(filter, blocks, params, result, sink);
      break;
    }
    case FilterKind::bbx_offline: {
      std::vector<imu::ImuSample> gathered;  // only when the caller streams the log
      if (!whole) {
        for (auto block = blocks.next(); !block.empty(); block = blocks.next())
          gathered.insert(gathered.end(), block.begin(), block.end());
        whole = gathered;
      } else {
        while (!blocks.next().empty()) {}  // the checks of every sample, as for a stream
      }
      run_offline_filter(*whole, params, given, result, sink);
      break;
    }
  }
  if (result.updates == 0)
    throw NoUpdate(fmt::format("none of the {} samples updated the filter (zero accel {}, zero mag "
                               "{}): no orientation was estimated", blocks.fetched(),
                               result.skipped_zero_accel, result.skipped_zero_mag));
  return result;
}

}  // namespace

FusionResult fuse(std::span<const imu::ImuSample> samples, const FuseParams& params) {
  FusionResult result;
  result.samples.reserve(samples.size());
  auto streamed = fuse(samples, params, [&result](const OrientationSample& s) {
    result.samples.push_back(s);
  });
  streamed.samples = std::move(result.samples);
  return streamed;
}

FusionResult fuse(std::span<const imu::ImuSample> samples, const FuseParams& params,
                  const OrientationSink& sink) {
  throw_if_invalid(params);
  const bool marg = params.mode == FusionMode::marg;
  // The whole log is here: every sample is checked before anything else is done with it.
  for (std::size_t k = 0; k < samples.size(); ++k)
    if (const auto why = calib::impossible_sample(samples[k], marg))
      throw std::invalid_argument(*why + " " + sample_name(k, samples[k]));
  FuseParams with_period = params;
  std::optional<SamplePeriodEstimate> estimate;
  if (!params.sample_period_s) {
    std::vector<double> t_s(samples.size());
    for (std::size_t k = 0; k < t_s.size(); ++k) t_s[k] = samples[k].t_s;
    estimate = estimate_sample_period(t_s);
    with_period.sample_period_s = estimate->sample_period_s;
  }
  bool handed = false;
  const SampleBlocks one_block = [&]() -> std::span<const imu::ImuSample> {
    if (handed) return {};
    handed = true;
    return samples;
  };
  BlockCursor blocks(one_block, marg, true);
  FusionResult result = run_fusion(blocks, samples, with_period, sink);
  result.period_estimate = estimate;
  return result;
}

FusionResult fuse_blocks(const SampleBlocks& blocks, const FuseParams& params,
                         const OrientationSink& sink) {
  throw_if_invalid(params);
  if (!params.sample_period_s)
    throw std::invalid_argument("fuse_blocks: sample_period_s must be given (a stream cannot estimate it)");
  BlockCursor cursor(blocks, params.mode == FusionMode::marg, false);
  return run_fusion(cursor, std::nullopt, params, sink);
}

}  // namespace bbx::fusion
