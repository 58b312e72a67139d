#pragma once
// What every fit returns besides its parameters: method and model names, quality figures (the
// key names carry their units), the gate results and free-text notes. Serialised into the
// calibration file (docs/calibration-file.md, "quality", "gates").
#include <map>
#include <string>
#include <vector>

#include <bbx/calib/gate.hpp>

namespace bbx::calib {

struct FitReport {
  std::string method;                      ///< how the parameters were estimated
  std::string model;                       ///< the correction model they parameterise
  std::map<std::string, double> quality;   ///< e.g. "norm_error_rms_after_mg"
  std::vector<Gate> gates;                 ///< all gates evaluated, passed or not
  std::vector<std::string> notes;          ///< caveats the reader must see (e.g. 2-D fit)
  [[nodiscard]] bool passed() const { return all_passed(gates); }
};

}  // namespace bbx::calib
