// apply / import / export subcommands: calibration files in and out (docs/calibration-file.md).
#include <bbx/calib/command.hpp>

#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include <bbx/calib/calibration_file.hpp>
#include <bbx/calib/calibration_validity.hpp>
#include <bbx/calib/imu_model.hpp>
#include <bbx/calib/report_text.hpp>

namespace bbx::calib {

Calibration read_calibration_input(const io::Input& in) {
  try {
    return read_calibration_text(in.bytes);
  } catch (const CalibrationFileError& e) {
    throw io::Failure(io::ExitCode::invalid, fmt::format("{}: calibration file: {}", in.name, e.what()));
  }
}

std::string apply_command(const SampleInput& in, const io::Input& calib_file) {
  const Calibration c = read_calibration_input(calib_file);
  const auto out = apply_calibration(c, in.table.samples);
  // The header is the CSV's first line (docs/bbx-parse.md "Reading imu.csv"): no provenance
  // comment, so every CSV reader takes it with default options.
  return write_sample_csv(out);
}

CommandResult import_command(const MatlabInputs& in, Calibration c, const ImportParams& p) {
  std::string paths, hashes;
  const auto note = [&](const io::Input& f) {
    paths += (paths.empty() ? "" : ";") + f.name;
    hashes += (hashes.empty() ? "" : ";") + f.sha256;
  };
  try {
    if (in.acel) {
      std::istringstream s(in.acel->bytes);
      c.accel = import_calib_acel(s, p.scales);
      note(*in.acel);
    }
    if (in.giro) {
      std::istringstream s(in.giro->bytes);
      c.gyro = import_calib_giro(s, p.scales);
      note(*in.giro);
    }
    if (in.mag) {
      std::istringstream s(in.mag->bytes);
      c.mag = import_calib_mag(s, p.scales, p.field_uT);
      note(*in.mag);
    }
  } catch (const MatlabFileError& e) {
    throw io::Failure(io::ExitCode::invalid, e.what());
  }
  if (paths.empty()) throw io::Failure(io::ExitCode::usage, "import: give --acel, --giro and/or --mag");
  for (const auto& problem : validity_problems(c))
    throw io::Failure(io::ExitCode::invalid,
                      fmt::format("{}: imported calibration {}: {}", paths, problem.field, problem.message));
  c.provenance.input_path = paths;
  c.provenance.input_sha256 = hashes;
  CommandResult out;
  out.text = "bbx-calib import\n" + format_calibration(c);
  out.calibration = std::move(c);
  return out;
}

std::vector<std::pair<std::string, std::string>> export_files(const Calibration& c, const MatlabScales& s) {
  std::vector<std::pair<std::string, std::string>> files;
  try {
    if (c.accel.calibrated) files.emplace_back("calib_acel.txt", export_calib_acel(c.accel, s));
    if (c.gyro.calibrated) files.emplace_back("calib_giro.txt", export_calib_giro(c.gyro, s));
    if (c.mag.calibrated) files.emplace_back("calib_mag.txt", export_calib_mag(c.mag, s));
  } catch (const std::invalid_argument& e) {  // e.g. a misalignment calib_acel.txt cannot hold
    throw io::Failure(io::ExitCode::invalid, std::string("export: ") + e.what());
  }
  return files;
}

}  // namespace bbx::calib
