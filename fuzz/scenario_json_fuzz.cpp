// libFuzzer harness for the scenario JSON reader and the run-size estimate (the simulation itself
// is not run: its cost is bounded by the estimate, not by the reader).
#include <bbx/sim/run_size.hpp>
#include <bbx/sim/scenario_json.hpp>

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const bbx::sim::Scenario s = bbx::sim::parse_scenario_json(text, "fuzz.json");
    (void)bbx::sim::run_size_problem(s);
    (void)bbx::sim::parse_scenario_json(bbx::sim::scenario_to_json(s), "round-trip");
  } catch (const bbx::sim::ScenarioError&) {
  }
  return 0;
}
