#pragma once
// Loading bbx-calib inputs: a dump (through libs/parse) or a CSV of samples.
#include <optional>
#include <string>
#include <vector>

#include <bbx/calib/sample_csv.hpp>
#include <bbx/parse/dump.hpp>

namespace bbx::calib_app {

struct Input {
  std::string path;
  std::string sha256;
  bool is_dump = false;
  std::optional<parse::ParseResult> dump;  ///< when is_dump
  calib::SampleTable table;                ///< samples (from the dump's #[m m]# or the CSV)
};

/// Throws std::runtime_error with a message naming the file on read/parse failure.
[[nodiscard]] Input load_input(const std::string& path, const calib::CsvInputParams& csv);

/// Samples usable for a sensor: flags for saturation / mag not fresh / overflow excluded.
[[nodiscard]] std::vector<Eigen::Vector3d> accel_of(const Input& in);
[[nodiscard]] std::vector<Eigen::Vector3d> gyro_of(const Input& in);
[[nodiscard]] std::vector<Eigen::Vector3d> mag_of(const Input& in);

}  // namespace bbx::calib_app
