#pragma once
// The formats a bbx tool reads, recognised from the first bytes of an input (classify once, in
// one place, so no tool sniffs formats its own way).
#include <string_view>

namespace bbx::io {

enum class FileKind {
  dump,              ///< serial dump: a "#[" marker line (docs/dump-format.md)
  imu_csv,           ///< CSV whose first non-comment line is a header naming t_s or ax_/gx_ columns
  calibration_json,  ///< JSON object with "format": "bbx-calibration" (docs/calibration-file.md)
  scenario_json,     ///< any other JSON object (docs/scenarios.md)
  matlab_txt,        ///< one number per line (thesis MATLAB calib_*.txt, Appendix A)
  unknown,
};

[[nodiscard]] FileKind classify(std::string_view bytes);
[[nodiscard]] std::string_view to_string(FileKind k);

}  // namespace bbx::io
