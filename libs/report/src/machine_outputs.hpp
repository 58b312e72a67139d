#pragma once
// The machine outputs of each step, in the formats of the tools that make them (bbx-parse,
// bbx-calib, bbx-event, bbx-nav, bbx-fuse), written beside report.html.
#include <string>
#include <utility>
#include <vector>

#include "evidence.hpp"

namespace bbx::report {

/// Names in the order they are written; calib.json only when the factory dump calibrated.
[[nodiscard]] std::vector<std::string> machine_output_names(const ReportInputs& in);

[[nodiscard]] std::vector<std::pair<std::string, std::string>> machine_outputs(const Evidence& e);

}  // namespace bbx::report
