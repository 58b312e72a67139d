#pragma once
// The samples of a calibration input: a dump (through libs/parse) or a CSV of samples, chosen by
// the classification of bbx::io (one place decides dump vs CSV).
#include <optional>
#include <string>
#include <vector>

#include <bbx/calib/sample_csv.hpp>
#include <bbx/io/input.hpp>
#include <bbx/parse/dump.hpp>

namespace bbx::calib {

struct SampleInput {
  std::string path;
  std::string sha256;
  bool is_dump = false;
  std::optional<parse::ParseResult> dump;  ///< when is_dump
  SampleTable table;                       ///< samples (from the dump's #[m m]# or the CSV)
};

/// Throws io::Failure(ExitCode::invalid) naming the file if it is neither a dump nor a CSV.
[[nodiscard]] SampleInput load_samples(const io::Input& in, const CsvInputParams& csv);
/// load_samples that also requires a dump.
[[nodiscard]] SampleInput load_dump(const io::Input& in);

/// Samples usable for a sensor: flags for saturation / mag not fresh / overflow excluded.
[[nodiscard]] std::vector<Eigen::Vector3d> accel_of(const SampleInput& in);
[[nodiscard]] std::vector<Eigen::Vector3d> gyro_of(const SampleInput& in);
[[nodiscard]] std::vector<Eigen::Vector3d> mag_of(const SampleInput& in);

}  // namespace bbx::calib
