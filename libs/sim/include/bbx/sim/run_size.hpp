#pragma once
// Size of a simulation run, estimated from the scenario before anything is computed, so that
// `duration_s: 1e9` is refused at once instead of exhausting memory (docs/scenarios.md, "Limits").
#include <string>

#include <bbx/sim/scenario.hpp>

namespace bbx::sim {

struct RunSizeParams {
  /// Largest estimated memory of a run's results [bytes], > 0. 1 GiB is ~2.5 h at 100 Hz.
  double max_bytes = 1024.0 * 1024.0 * 1024.0;
  /// Also counts the 1 kHz truth table (bbx-sim --truth-internal).
  bool internal_truth = false;
};

struct RunSize {
  double duration_s = 0.0;
  double ticks = 0.0;             ///< data-ready ticks (output samples)
  double internal_samples = 0.0;  ///< 1 kHz model steps
  double bytes = 0.0;             ///< estimated memory of the results
};

[[nodiscard]] RunSize estimate_run_size(const Scenario& scenario, const RunSizeParams& p = {});

/// Empty if the run fits, else the reason with the estimate and the limit.
[[nodiscard]] std::string run_size_problem(const Scenario& scenario, const RunSizeParams& p = {});

}  // namespace bbx::sim
