// apply / import / export subcommands: calibration files in and out (docs/calibration-file.md).
#include <bbx/calib/command.hpp>

#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include <bbx/calib/calibration_file.hpp>
#include <bbx/calib/calibration_validity.hpp>
#include <bbx/calib/imu_model.hpp>
#include <bbx/calib/report_text.hpp>
#include <bbx/parse/damage.hpp>
#include <bbx/version.hpp>

namespace bbx::calib {

Calibration read_calibration_input(const io::Input& in) {
  try {
    return read_calibration_text(in.bytes);
  } catch (const CalibrationFileError& e) {
    throw io::Failure(io::ExitCode::invalid, fmt::format("{}: calibration file: {}", in.name, e.what()));
  }
}

ApplyResult apply_command(const SampleInput& in, const io::Input& calib_file) {
  const Calibration c = read_calibration_input(calib_file);
  ApplyResult r;
  // The header is the CSV's first line (docs/bbx-parse.md "Reading imu.csv"): no provenance
  // comment, so every CSV reader takes it with default options; provenance is in the sidecar.
  r.csv = write_sample_csv(apply_calibration(c, in.table.samples));
  nlohmann::ordered_json input{{"path", in.path}, {"sha256", in.sha256},
                               {"format", in.is_dump ? "dump" : "csv"},
                               {"samples", in.table.samples.size()}};
  if (in.dump) {
    r.warnings = parse::damage_warnings(*in.dump, "calibrated");
    input["parse_errors"] = in.dump->error_count();
    input["missing_samples"] = in.dump->imu.missing_samples;
  }
  const auto& p = c.provenance;
  if (p.forced) r.warnings.emplace_back("the calibration file was written with --force despite failed quality gates");
  const auto corrected = [&](bool calibrated, bool present) { return calibrated && present; };
  r.sidecar = {{"tool", "bbx-calib"},
               {"command", "apply"},
               {"bbx_version", bbx::version_string},
               {"git_hash", bbx::git_hash},
               {"input", input},
               {"calibration",
                {{"path", calib_file.name},
                 {"sha256", calib_file.sha256},
                 {"file_provenance",
                  {{"tool", p.tool}, {"tool_version", p.tool_version}, {"git_hash", p.git_hash},
                   {"created_utc", p.created_utc}, {"command", p.command},
                   {"input_sha256", p.input_sha256}, {"forced", p.forced}}},
                 {"gyro_corrected", corrected(c.gyro.calibrated, in.table.has_gyro)},
                 {"accel_corrected", corrected(c.accel.calibrated, in.table.has_accel)},
                 {"mag_corrected", corrected(c.mag.calibrated, in.table.has_mag)}}},
               {"output", {{"rows", in.table.samples.size()}, {"header_line", 1}}},
               {"warnings", r.warnings}};
  return r;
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
