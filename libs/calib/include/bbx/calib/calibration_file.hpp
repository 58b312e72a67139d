#pragma once
// JSON (de)serialisation of Calibration, schema in docs/calibration-file.md. Output is
// deterministic: the same Calibration gives byte-identical text.
#include <istream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include <bbx/calib/calibration.hpp>

namespace bbx::calib {

/// A calibration file that is not valid JSON or breaks the schema; `field` is the JSON pointer
/// of the offending key (e.g. "/accel/matrix").
class CalibrationFileError : public std::runtime_error {
 public:
  CalibrationFileError(const std::string& field, const std::string& what)
      : std::runtime_error(field + ": " + what), field_(field) {}
  [[nodiscard]] const std::string& field() const { return field_; }

 private:
  std::string field_;
};

[[nodiscard]] nlohmann::ordered_json to_json(const Calibration& c);
[[nodiscard]] nlohmann::ordered_json to_json(const FitReport& r);
[[nodiscard]] nlohmann::ordered_json to_json(const ImuSelfTestResult& r);
[[nodiscard]] nlohmann::ordered_json to_json(const MagSelfTestResult& r);
[[nodiscard]] nlohmann::ordered_json to_json(const DriftResult& r);

/// Text of the file (2-space indent, trailing newline).
[[nodiscard]] std::string write_calibration(const Calibration& c);

/// Reads the parameters and provenance (quality and gates are read back as well). Throws
/// CalibrationFileError naming the field on any schema violation, including a newer
/// schema_version than this build supports.
[[nodiscard]] Calibration read_calibration(std::istream& in);
[[nodiscard]] Calibration read_calibration_text(const std::string& text);

}  // namespace bbx::calib
