#include <bbx/fusion/sample_period.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

namespace bbx::fusion {

SamplePeriodEstimate estimate_sample_period(std::span<const double> t_s) {
  if (t_s.size() < 2)
    throw std::invalid_argument(
        fmt::format("sample period: need at least 2 samples, got {}", t_s.size()));
  std::vector<double> steps(t_s.size() - 1);
  SamplePeriodEstimate e;
  e.steps = steps.size();
  for (std::size_t k = 1; k < t_s.size(); ++k) {
    steps[k - 1] = t_s[k] - t_s[k - 1];
    if (!(steps[k - 1] > 0.0)) ++e.non_increasing_steps;
  }
  e.min_step_s = *std::min_element(steps.begin(), steps.end());
  e.max_step_s = *std::max_element(steps.begin(), steps.end());
  std::vector<double> sorted = steps;
  const auto mid = sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2);
  std::nth_element(sorted.begin(), mid, sorted.end());
  const double median = *mid;
  if (!std::isfinite(median) || median <= 0.0)
    throw std::invalid_argument(
        fmt::format("sample period: median time step {} s is not positive", median));
  const double rate_hz = 1.0 / median;
  const double rounded_hz = std::round(rate_hz);
  e.sample_period_s =
      (rounded_hz >= 1.0 && std::abs(rate_hz - rounded_hz) <= 1e-6 * rate_hz) ? 1.0 / rounded_hz
                                                                              : median;
  for (const double s : steps)
    if (std::abs(s - e.sample_period_s) > 0.01 * e.sample_period_s) ++e.irregular_steps;
  return e;
}

}  // namespace bbx::fusion
