#include <bbx/calib/gate.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace bbx::calib {

Gate gate_at_most(std::string name, double value, double limit, std::string unit,
                  std::string advice) {
  return Gate{std::move(name), value, limit, "<=", std::move(unit),
              std::isfinite(value) && value <= limit, std::move(advice)};
}

Gate gate_at_least(std::string name, double value, double limit, std::string unit,
                   std::string advice) {
  return Gate{std::move(name), value, limit, ">=", std::move(unit),
              std::isfinite(value) && value >= limit, std::move(advice)};
}

Gate gate_true(std::string name, bool ok, std::string advice) {
  return Gate{std::move(name), ok ? 1.0 : 0.0, 1.0, ">=", "", ok, std::move(advice)};
}

bool all_passed(const std::vector<Gate>& gates) {
  return std::all_of(gates.begin(), gates.end(), [](const Gate& g) { return g.passed; });
}

std::vector<Gate> failed_gates(const std::vector<Gate>& gates) {
  std::vector<Gate> out;
  std::copy_if(gates.begin(), gates.end(), std::back_inserter(out),
               [](const Gate& g) { return !g.passed; });
  return out;
}

}  // namespace bbx::calib
