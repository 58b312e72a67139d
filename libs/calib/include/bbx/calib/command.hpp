#pragma once
// The calibration procedures behind bbx-calib's subcommands (docs/calibration-file.md): each takes
// its inputs and a Params struct and returns a CommandResult; bbx-calib only prints it and
// writes the calibration file.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include <bbx/calib/calibration.hpp>
#include <bbx/calib/sample_input.hpp>
#include <bbx/io/exit_code.hpp>
#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>

namespace bbx::calib {

struct CommandResult {
  std::optional<Calibration> calibration;  ///< the file to write (subcommands that make one)
  bool gates_passed = true;                ///< false: refuse to write unless forced
  std::string failed_gates;                ///< comma-separated names of the failed gates
  std::string text;                        ///< readable summary
  nlohmann::ordered_json json;             ///< machine summary (subcommands without a file)
  io::ExitCode verdict = io::ExitCode::ok; ///< check_failed: self-test / drift / check gate
};

/// A calibration that starts from `base` (other sensors kept) with fresh provenance.
struct StartParams {
  std::optional<Calibration> base;  ///< --base
  std::string command;              ///< subcommand and method, recorded
  std::string created_utc;          ///< ISO 8601; empty: now (UTC)
  bool forced = false;              ///< --force, recorded in the file
};
[[nodiscard]] Calibration start_calibration(const StartParams& p);

struct FitCommandParams {
  std::string method;                                     ///< per sensor, see each function
  double gravity_mps2 = imu::standard_gravity_mps2;     ///< |a| the accelerometer is fit to
  std::optional<double> field_uT;                         ///< expected local field (x1.5 check)
};

/// method: mean | static-intervals (thesis 2.10).
[[nodiscard]] CommandResult gyro_command(const SampleInput& in, Calibration c,
                                         const FitCommandParams& p);
/// method: six-point | lsq | axis | misalignment.
[[nodiscard]] CommandResult accel_command(const SampleInput& in, Calibration c,
                                          const FitCommandParams& p);
/// method: minmax | lq | eye | diag | sym | auto | 2d.
[[nodiscard]] CommandResult mag_command(const SampleInput& in, Calibration c,
                                        const FitCommandParams& p);

/// Self-test verdicts (and drift) of a dump; verdict check_failed if one failed, invalid if the
/// dump has no self-test record.
[[nodiscard]] CommandResult selftest_command(const SampleInput& dump, bool json);
/// The factory record's self-tests, gyro averages, six-point and min/max -> a calibration.
[[nodiscard]] CommandResult factory_command(const SampleInput& dump, Calibration c,
                                            const FitCommandParams& p);

/// Gyro bias from the dump's power-on calibration averages (section l, Defs.h OPC_GX..GZ) at the
/// power-on calibration's own full scale. Throws io::Failure(invalid) naming what is missing.
[[nodiscard]] Eigen::Vector3d poweron_gyro_bias_rads(const parse::ParseResult& dump);

}  // namespace bbx::calib

#include <utility>
#include <vector>

#include <bbx/calib/matlab_files.hpp>

namespace bbx::calib {

/// A calibration file read through bbx::io: schema and validity rules applied
/// (calibration_validity.hpp). Throws io::Failure(invalid) naming the file and the field.
[[nodiscard]] Calibration read_calibration_input(const io::Input& in);

/// `apply`: the calibrated samples as CSV (header on line 1, no comment) and its sidecar JSON with
/// the provenance (docs/calibration-file.md "apply"): tool and version, input and calibration file
/// paths and SHA-256, the calibration file's own provenance, what was corrected, the dump's damage.
struct ApplyResult {
  std::string csv;
  nlohmann::ordered_json sidecar;
  std::vector<std::string> warnings;  ///< also in sidecar["warnings"]
};
[[nodiscard]] ApplyResult apply_command(const SampleInput& in, const io::Input& calib_file);

struct MatlabInputs {
  const io::Input* acel = nullptr;  ///< calib_acel.txt
  const io::Input* giro = nullptr;  ///< calib_giro.txt
  const io::Input* mag = nullptr;   ///< calib_mag.txt
};
struct ImportParams {
  MatlabScales scales;              ///< of the MATLAB capture (thesis: +-2 g, +-250 dps, 16 bit)
  std::optional<double> field_uT;   ///< not in calib_mag.txt; recorded if given
};
/// `import`: MATLAB files -> calibration (validity rules applied; invalid input otherwise).
[[nodiscard]] CommandResult import_command(const MatlabInputs& in, Calibration c, const ImportParams& p);

/// `export`: (file name, text) of calib_acel/giro/mag.txt for each calibrated sensor, written
/// with round-trip-exact digits (export -> import reproduces every parameter).
[[nodiscard]] std::vector<std::pair<std::string, std::string>> export_files(const Calibration& c,
                                                                            const MatlabScales& s);

}  // namespace bbx::calib
