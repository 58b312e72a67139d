#pragma once
// Closed-form truth trajectory of a scenario: each segment is an analytic function of time from
// its start state, so attitude, angular velocity, position, velocity and acceleration are exact
// and mutually consistent at any t (no integration error except where noted in docs/scenarios.md).
#include <memory>
#include <vector>

#include <bbx/sim/scenario.hpp>
#include <bbx/sim/truth.hpp>

namespace bbx::sim {

class Trajectory {
 public:
  /// Builds the segment chain. Throws ScenarioError (scenario.hpp) if validate() fails.
  explicit Trajectory(const Scenario& scenario);
  ~Trajectory();
  Trajectory(Trajectory&&) noexcept;
  Trajectory& operator=(Trajectory&&) noexcept;
  Trajectory(const Trajectory&) = delete;
  Trajectory& operator=(const Trajectory&) = delete;

  /// Truth at t_s (clamped to [0, duration]).
  [[nodiscard]] TruthState at(double t_s) const;
  [[nodiscard]] double duration_s() const;
  [[nodiscard]] const std::vector<CrashTruth>& crashes() const;
  /// Start time of each segment.
  [[nodiscard]] const std::vector<double>& segment_starts_s() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bbx::sim
