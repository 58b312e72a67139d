#pragma once
// Where a CSV output's sidecar JSON (its provenance: tool, version, input hashes, parameters) goes
// when the user names none: next to the CSV, `.csv` replaced by `.json` (`run.csv` -> `run.json`;
// any other name gets `.json` appended). No sidecar by default for standard output. bbx-fuse and
// bbx-calib apply use it; the path is claimed like every other output (docs/exit-codes.md).
#include <string>

namespace bbx::io {

/// "" when `output_path` is "-" (standard output).
[[nodiscard]] std::string default_sidecar_path(const std::string& output_path);

}  // namespace bbx::io
