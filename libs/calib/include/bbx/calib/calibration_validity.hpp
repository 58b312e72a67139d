#pragma once
// Validity rules every calibration read from a file must meet (docs/calibration-file.md,
// "Validity"): the same physical limits the fits rely on, so a hand-edited, corrupted or
// hostile file cannot feed an impossible model (a reflection, a singular matrix, a bias of
// 1e200) to the fusion. Quality gates (residuals, coverage) are not re-checked: they need data.
#include <string>
#include <vector>

#include <bbx/calib/calibration.hpp>

namespace bbx::calib {

struct ValidityProblem {
  std::string field;    ///< JSON pointer, e.g. "/accel/matrix"
  std::string message;  ///< what is wrong, with the value
};

/// Empty when valid. Only sections with calibrated == true are checked.
[[nodiscard]] std::vector<ValidityProblem> validity_problems(const Calibration& c);

}  // namespace bbx::calib
