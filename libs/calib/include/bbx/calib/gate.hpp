#pragma once
// Quality gates: every fit reports named checks with the measured number and the limit, so a
// refusal says which gate failed and what data to collect (issue 4, "Quality gates").
#include <string>
#include <vector>

namespace bbx::calib {

struct Gate {
  std::string name;      ///< stable identifier, e.g. "mag.coverage"
  double value = 0.0;    ///< measured figure (unit in `unit`)
  double limit = 0.0;    ///< the threshold it is compared with
  std::string relation;  ///< "<=" or ">=" (value relation limit must hold)
  std::string unit;      ///< unit of value and limit ("", "%", "uT", "mg", ...)
  bool passed = false;
  std::string advice;    ///< what to do when it fails (what data to collect)
  friend bool operator==(const Gate&, const Gate&) = default;
};

/// A gate passing when value <= limit (NaN never passes).
[[nodiscard]] Gate gate_at_most(std::string name, double value, double limit, std::string unit,
                                std::string advice);
/// A gate passing when value >= limit (NaN never passes).
[[nodiscard]] Gate gate_at_least(std::string name, double value, double limit, std::string unit,
                                 std::string advice);
/// A yes/no gate (value 1 = true, limit 1).
[[nodiscard]] Gate gate_true(std::string name, bool ok, std::string advice);

[[nodiscard]] bool all_passed(const std::vector<Gate>& gates);
/// The failed gates, in order.
[[nodiscard]] std::vector<Gate> failed_gates(const std::vector<Gate>& gates);

}  // namespace bbx::calib
