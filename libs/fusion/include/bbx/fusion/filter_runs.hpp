#pragma once
// One filter run over a whole recording of aligned samples (frame F), one quaternion
// nwu_from_f per input sample. fuse() (fuse.hpp) streams the online filters itself and calls
// run_bbx_offline here; the BROAD benchmark (bench/broad) and the filter tests call these on
// recordings that are already vectors in frame F.
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Geometry>

#include <bbx/fusion/bbx_ahrs.hpp>
#include <bbx/fusion/madgwick.hpp>
#include <bbx/fusion/mahony.hpp>

namespace bbx::fusion {

/// Aligned inputs; mag_uT may be empty (6-axis run).
struct AlignedInputs {
  std::span<const Eigen::Vector3d> gyro_rads;
  std::span<const Eigen::Vector3d> accel_mps2;
  std::span<const Eigen::Vector3d> mag_uT;
};

using Orientations = std::vector<Eigen::Quaterniond>;

[[nodiscard]] Orientations run_madgwick(const AlignedInputs& in, const MadgwickParams& params,
                                        double sample_period_s,
                                        const Eigen::Quaterniond& initial);
[[nodiscard]] Orientations run_mahony(const AlignedInputs& in, const MahonyParams& params,
                                      double sample_period_s, const Eigen::Quaterniond& initial);
/// `initial` empty: the filter initialises itself from the first sample (bbx_ahrs.hpp).
[[nodiscard]] Orientations run_bbx(const AlignedInputs& in, const BbxAhrsParams& params,
                                   double sample_period_s,
                                   const std::optional<Eigen::Quaterniond>& initial);
/// Offline form (docs/fusion.md "Offline variant"): a forward pass to converge, a backward pass
/// from its final state, a forward pass from the backward pass's final state; the output is
/// the normalised mean of the last two passes' quaternions at each sample.
[[nodiscard]] Orientations run_bbx_offline(const AlignedInputs& in, const BbxAhrsParams& params,
                                           double sample_period_s,
                                           const std::optional<Eigen::Quaterniond>& initial);

}  // namespace bbx::fusion
