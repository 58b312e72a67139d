#pragma once
// Scenario files (JSON, docs/scenarios.md). Unknown keys are errors; every error names the JSON
// path of the offending field.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include <bbx/sim/scenario.hpp>

namespace bbx::sim {

class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string source, std::string path, std::string what)
      : std::runtime_error(source + ": " + path + ": " + what),
        source_(std::move(source)), path_(std::move(path)) {}
  [[nodiscard]] const std::string& source() const { return source_; }  ///< file name or "<string>"
  [[nodiscard]] const std::string& path() const { return path_; }      ///< JSON pointer of the field

 private:
  std::string source_;
  std::string path_;
};

[[nodiscard]] Scenario parse_scenario_json(std::string_view text,
                                           const std::string& source = "<string>");
[[nodiscard]] Scenario load_scenario_file(const std::filesystem::path& path);
/// Serialises every field (defaults included) so parse(to_json(s)) reproduces s.
[[nodiscard]] std::string scenario_to_json(const Scenario& scenario);

}  // namespace bbx::sim
