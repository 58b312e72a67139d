#pragma once
// The sample period from the data's own time base (t_s), as the MATLAB scripts use a fixed
// SamplePeriod (0.01 s): the median step, snapped to 1 / round(rate) when the rate is within
// 1 ppm of an integer number of hertz (so 100 Hz data gives exactly 0.01 s despite the decimal
// rounding of t_s in a CSV).
#include <cstddef>
#include <span>

namespace bbx::fusion {

struct SamplePeriodEstimate {
  double sample_period_s = 0.0;
  double min_step_s = 0.0;
  double max_step_s = 0.0;
  std::size_t steps = 0;
  /// Steps differing from the period by more than 1 % (gaps, jitter): these are integrated with
  /// the nominal period, as the MATLAB class does; reported so the user can judge.
  std::size_t irregular_steps = 0;
  std::size_t non_increasing_steps = 0;  ///< t_s[k] <= t_s[k-1]
};

/// Throws std::invalid_argument if fewer than 2 times or the median step is not positive.
[[nodiscard]] SamplePeriodEstimate estimate_sample_period(std::span<const double> t_s);

}  // namespace bbx::fusion
