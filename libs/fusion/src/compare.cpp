#include <bbx/fusion/compare.hpp>

namespace bbx::fusion {

FilterComparison compare_filters(std::span<const imu::ImuSample> samples,
                                 const FuseParams& params, std::span<const FilterKind> filters) {
  FilterComparison c;
  for (const FilterKind kind : filters) {
    FuseParams p = params;
    p.filter = kind;
    c.filters.push_back(kind);
    c.runs.push_back(fuse(samples, p));
  }
  return c;
}

}  // namespace bbx::fusion
