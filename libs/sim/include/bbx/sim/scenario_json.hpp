#pragma once
// Scenario files (JSON, docs/scenarios.md). Unknown keys are errors; every error names the JSON
// path of the offending field (ScenarioError, scenario.hpp).
#include <filesystem>
#include <string>
#include <string_view>

#include <bbx/sim/scenario.hpp>

namespace bbx::sim {

[[nodiscard]] Scenario parse_scenario_json(std::string_view text,
                                           const std::string& source = "<string>");
[[nodiscard]] Scenario load_scenario_file(const std::filesystem::path& path);
/// Serialises every field (defaults included) so parse(to_json(s)) reproduces s.
[[nodiscard]] std::string scenario_to_json(const Scenario& scenario);

}  // namespace bbx::sim
