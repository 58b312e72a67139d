#pragma once
// Every filter on one input, for the comparison panel of a report (bbx-fuse --compare).
#include <span>
#include <vector>

#include <bbx/fusion/fuse.hpp>

namespace bbx::fusion {

inline constexpr FilterKind all_filters[] = {FilterKind::madgwick, FilterKind::mahony,
                                             FilterKind::bbx, FilterKind::bbx_offline};

struct FilterComparison {
  std::vector<FilterKind> filters;
  std::vector<FusionResult> runs;  ///< one per filter, same order, each with its samples
};

/// fuse() once per filter with params (only `filter` changes). Same errors as fuse().
[[nodiscard]] FilterComparison compare_filters(std::span<const imu::ImuSample> samples,
                                               const FuseParams& params,
                                               std::span<const FilterKind> filters = all_filters);

}  // namespace bbx::fusion
