// bbx-fuse: calibrated, aligned Madgwick orientation (IMU or MARG) of a dump or an imu.csv.
// Thin front end: fills bbx::fusion::FuseParams from the command line, reads the input, applies
// the calibration with bbx::calib, calls bbx::fusion::fuse, writes the CSV and the sidecar JSON.
// Exit codes (docs/fusion.md): 0 ok, 2 usage, 3 input, 4 calibration, 5 processing, 6 output.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <future>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <bbx/calib/calibration_file.hpp>
#include <bbx/calib/imu_model.hpp>
#include <bbx/fusion/fuse.hpp>
#include <bbx/fusion/orientation_csv.hpp>
#include <bbx/parse/dump.hpp>
#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>
#include <bbx/parse/sha256.hpp>
#include <bbx/version.hpp>

#include "imu_csv_reader.hpp"
#include "mapped_file.hpp"

namespace {

enum ExitCode : int {
  ok = 0,
  usage = 2,
  input_error = 3,
  calib_error = 4,
  processing = 5,
  output_error = 6
};

struct Options {
  std::string input_path;
  std::string output_path;
  std::string meta_path;
  bool imu = false;
  bool marg = false;
  std::string init = "identity";
  std::string alignment = "seed";
  std::string calib_path;
  bool gyro_bias_from_dump = false;
  std::string input_format = "auto";
  std::optional<double> sample_period_s;
};

std::optional<std::string> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return std::nullopt;
  const std::streamoff size = in.tellg();
  if (size < 0) return std::nullopt;
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.seekg(0);
  if (!in.read(bytes.data(), size)) return std::nullopt;
  return bytes;
}

// A dump has "#[" marker lines (after optional console lines); an imu.csv starts with its
// header. A cheap sniff, so a large CSV is not run through the dump parser.
bool looks_like_dump(std::string_view text) {
  std::size_t pos = 0;
  for (int lines = 0; lines < 50 && pos < text.size(); ++lines) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string_view line = text.substr(pos, end - pos);
    if (line.starts_with("#[")) return true;
    if (line.find("t_s") != std::string_view::npos) return false;
    pos = end + 1;
  }
  return false;
}

// "seed", "none" or nine comma-separated numbers (row-major f_from_mpu).
std::optional<bbx::fusion::Alignment> parse_alignment(const std::string& text) {
  if (text == "seed") return bbx::fusion::Alignment::seed();
  if (text == "none") return bbx::fusion::Alignment::none();
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (used != item.size()) return std::nullopt;
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }
  if (v.size() != 9) return std::nullopt;
  Eigen::Matrix3d m;
  m << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8];
  return bbx::fusion::Alignment::from_f_from_mpu(m);
}

// Gyro bias from the dump's power-on calibration averages (section l, Defs.h OPC_GX..GZ),
// converted with the power-on calibration's own full scale (cal_gyro_fs_code).
std::optional<Eigen::Vector3d> poweron_gyro_bias_rads(const bbx::parse::ParseResult& r,
                                                      std::string& why_not) {
  const auto& l = r.poweron;
  if (!l.present) {
    why_not = "the dump has no power-on calibration section (l)";
    return std::nullopt;
  }
  const auto code = l.integer("cal_gyro_fs_code");
  const auto gx = l.integer("cal_mean_gx_raw"), gy = l.integer("cal_mean_gy_raw"),
             gz = l.integer("cal_mean_gz_raw");
  if (!code || !gx || !gy || !gz) {
    why_not = "cal_gyro_fs_code or cal_mean_g[xyz]_raw missing in section l";
    return std::nullopt;
  }
  const auto lsb_per_dps = bbx::imu::gyro_lsb_per_dps(static_cast<int>(*code));
  if (!lsb_per_dps) {
    why_not = fmt::format("cal_gyro_fs_code = {} is not 0..3", *code);
    return std::nullopt;
  }
  const double k = bbx::imu::rad_per_deg / *lsb_per_dps;
  return Eigen::Vector3d(static_cast<double>(*gx) * k, static_cast<double>(*gy) * k,
                         static_cast<double>(*gz) * k);
}

nlohmann::json matrix_json(const Eigen::Matrix3d& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2)});
  return rows;
}
nlohmann::json vector_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

std::string default_meta_path(const std::string& output_path) {
  const std::string suffix = ".csv";
  if (output_path.size() > suffix.size() &&
      output_path.compare(output_path.size() - suffix.size(), suffix.size(), suffix) == 0)
    return output_path.substr(0, output_path.size() - suffix.size()) + ".json";
  return output_path + ".json";
}

}  // namespace

int main(int argc, char** argv) {
  bbx::fusion::FuseParams params;
  Options opt;
  CLI::App app{"bbx-fuse: Madgwick IMU/MARG orientation of a bbx dump or imu.csv (docs/fusion.md)"};
  app.add_option("input", opt.input_path,
                 "dump, or imu.csv (bbx-parse columns; the SI columns suffice)")
      ->required();
  app.add_option("-o,--output", opt.output_path, "orientation CSV path, '-' for stdout")->required();
  app.add_option("--meta", opt.meta_path,
                 "sidecar JSON path (default: the output path with .csv replaced by .json; with "
                 "-o - only if given)");
  auto* imu_flag = app.add_flag("--imu", opt.imu, "accel + gyro only (6-axis, MATLAB UpdateIMU)");
  auto* marg_flag = app.add_flag("--marg", opt.marg,
                                 "accel + gyro + magnetometer (9-axis, MATLAB Update; default)");
  imu_flag->excludes(marg_flag);
  app.add_option("--beta", params.madgwick.beta, "filter gain [rad/s]")->capture_default_str();
  app.add_option("--init", opt.init, "initial quaternion: identity (MATLAB default) | ecompass")
      ->check(CLI::IsMember({"identity", "ecompass"}))
      ->capture_default_str();
  app.add_option("--ecompass-window-s", params.ecompass.window_s,
                 "static window at the start for --init ecompass [s]")
      ->capture_default_str();
  app.add_option("--alignment", opt.alignment,
                 "seed (thesis 4.3.1) | none (input already in one frame) | 9 comma-separated "
                 "numbers: f_from_mpu row-major (the magnetometer follows via the AK8963 axes)")
      ->capture_default_str();
  app.add_option("--calib", opt.calib_path, "bbx-calib calibration JSON, applied before fusion");
  app.add_flag("--gyro-bias-from-dump", opt.gyro_bias_from_dump,
               "gyro bias from the dump's power-on calibration averages (replaces the "
               "calibration file's gyro bias)");
  app.add_option("--input-format", opt.input_format, "auto | dump | csv")
      ->check(CLI::IsMember({"auto", "dump", "csv"}))
      ->capture_default_str();
  app.add_option("--sample-period-s", opt.sample_period_s,
                 "override the sample period (default: the dump's declared period, or the median "
                 "step of t_s) [s]");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? ok : usage;
  }

  params.mode = opt.imu ? bbx::fusion::FusionMode::imu : bbx::fusion::FusionMode::marg;
  params.init =
      opt.init == "ecompass" ? bbx::fusion::InitMode::ecompass : bbx::fusion::InitMode::identity;
  params.sample_period_s = opt.sample_period_s;
  const auto alignment = parse_alignment(opt.alignment);
  if (!alignment) {
    fmt::print(stderr, "bbx-fuse: --alignment '{}': expected seed, none or 9 numbers\n",
               opt.alignment);
    return usage;
  }
  params.alignment = *alignment;
  if (const auto reasons = params.validate(); !reasons.empty()) {
    for (const auto& r : reasons) fmt::print(stderr, "bbx-fuse: {}\n", r);
    return usage;
  }
  const bool marg = params.mode == bbx::fusion::FusionMode::marg;

  std::vector<std::string> warnings;
  const auto warn = [&warnings](const std::string& w) {
    fmt::print(stderr, "bbx-fuse: WARNING: {}\n", w);
    warnings.push_back(w);
  };

  // Input.
  const auto input_file = bbx::fuse_app::MappedFile::open(opt.input_path);
  if (!input_file) {
    fmt::print(stderr, "bbx-fuse: cannot read input '{}'\n", opt.input_path);
    return input_error;
  }
  const std::string_view input = input_file->view();
  // The input's SHA-256 for the sidecar, on the second core while the input is parsed and fused.
  auto input_sha256 = std::async(std::launch::async, [input] { return bbx::parse::sha256_hex(input); });
  const bool is_dump =
      opt.input_format == "dump" || (opt.input_format == "auto" && looks_like_dump(input));
  std::vector<bbx::imu::ImuSample> samples;
  std::optional<bbx::parse::ParseResult> dump;
  nlohmann::json input_meta;
  if (is_dump) {
    bbx::parse::ParseOptions popt;
    popt.source_name = opt.input_path;
    dump = bbx::parse::parse_dump(input, popt);
    if (!dump->is_dump) {
      fmt::print(stderr, "bbx-fuse: {}: not a bbx dump\n", opt.input_path);
      return input_error;
    }
    if (dump->error_count() > 0)
      warn(fmt::format("the dump has {} parse errors (bbx-parse reports them); fused the {} "
                       "accepted samples",
                       dump->error_count(), dump->imu.samples.size()));
    if (dump->imu.missing_samples > 0)
      warn(fmt::format("{} of {} recorded samples are missing from the dump; the filter steps "
                       "over them with the nominal period",
                       dump->imu.missing_samples, dump->imu.expected_samples));
    if (!dump->imu.chronological)
      warn("the dump's ring buffer could not be unrolled: samples are in address order");
    samples = dump->imu.samples;
    if (!params.sample_period_s && dump->imu.sample_period_s)
      params.sample_period_s = dump->imu.sample_period_s;  // the period the dump declares
    input_meta = {{"format", "dump"},
                  {"parse_errors", dump->error_count()},
                  {"parse_warnings", dump->warning_count()},
                  {"missing_samples", dump->imu.missing_samples}};
  } else {
    try {
      samples = bbx::fuse_app::read_imu_csv(input, marg);
    } catch (const std::exception& e) {
      fmt::print(stderr, "bbx-fuse: {}: {}\n", opt.input_path, e.what());
      return input_error;
    }
    input_meta = {{"format", "imu.csv"}};
  }
  if (samples.size() < 2) {
    fmt::print(stderr, "bbx-fuse: {}: {} samples, need at least 2\n", opt.input_path,
               samples.size());
    return input_error;
  }

  // Calibration: bbx::calib applies it; libs/fusion never sees the file.
  bbx::calib::Calibration calibration;
  nlohmann::json calib_meta;
  if (!opt.calib_path.empty()) {
    const auto text = read_file(opt.calib_path);
    if (!text) {
      fmt::print(stderr, "bbx-fuse: cannot read calibration '{}'\n", opt.calib_path);
      return calib_error;
    }
    try {
      calibration = bbx::calib::read_calibration_text(*text);
    } catch (const std::exception& e) {
      fmt::print(stderr, "bbx-fuse: {}: {}\n", opt.calib_path, e.what());
      return calib_error;
    }
    calib_meta["path"] = opt.calib_path;
    calib_meta["sha256"] = bbx::parse::sha256_hex(*text);
    calib_meta["file_provenance"] = {{"tool", calibration.provenance.tool},
                                     {"tool_version", calibration.provenance.tool_version},
                                     {"created_utc", calibration.provenance.created_utc},
                                     {"input_sha256", calibration.provenance.input_sha256},
                                     {"forced", calibration.provenance.forced}};
    if (calibration.provenance.forced)
      warn("the calibration file was written with --force despite failed quality gates");
  } else {
    warn(std::string("NO CALIBRATION FILE (--calib): accelerometer offset/scale and magnetometer "
                     "hard/soft iron") +
         (opt.gyro_bias_from_dump ? "" : " and gyro bias") +
         " are uncorrected; orientation, heading above all, may be wrong");
  }
  std::string gyro_bias_source = calibration.gyro.calibrated ? "calibration file" : "none";
  if (opt.gyro_bias_from_dump) {
    if (!dump) {
      fmt::print(stderr, "bbx-fuse: --gyro-bias-from-dump needs a dump as input\n");
      return usage;
    }
    std::string why_not;
    const auto bias = poweron_gyro_bias_rads(*dump, why_not);
    if (!bias) {
      fmt::print(stderr, "bbx-fuse: --gyro-bias-from-dump: {}\n", why_not);
      return calib_error;
    }
    if (calibration.gyro.calibrated)
      warn("the dump's power-on gyro bias replaces the calibration file's gyro bias");
    calibration.gyro.calibrated = true;
    calibration.gyro.bias_rads = *bias;
    gyro_bias_source = "dump power-on calibration averages";
  }
  if (!opt.calib_path.empty()) {
    if (!calibration.gyro.calibrated) warn("the calibration has no gyro bias: gyro uncorrected");
    if (!calibration.accel.calibrated)
      warn("the calibration has no accelerometer model: accelerometer uncorrected");
    if (marg && !calibration.mag.calibrated)
      warn("the calibration has no magnetometer model: MARG uses an uncorrected magnetometer");
  }
  const bool calibrate = !opt.calib_path.empty() || opt.gyro_bias_from_dump;
  calib_meta["applied"] = calibrate;
  calib_meta["gyro"] = {{"calibrated", calibration.gyro.calibrated},
                        {"source", gyro_bias_source},
                        {"bias_rads", vector_json(calibration.gyro.bias_rads)}};
  calib_meta["accel"] = {{"calibrated", calibration.accel.calibrated},
                         {"offset_mps2", vector_json(calibration.accel.offset_mps2)},
                         {"matrix", matrix_json(calibration.accel.matrix)}};
  calib_meta["mag"] = {{"calibrated", calibration.mag.calibrated},
                       {"hard_iron_uT", vector_json(calibration.mag.hard_iron_uT)},
                       {"soft_iron", matrix_json(calibration.mag.soft_iron)}};
  if (calibrate) {
    const bbx::calib::ImuModel model(calibration);
    for (auto& s : samples) s = model.apply(s);  // in place: a long log is not held twice
  }

  // Fusion, streamed straight into the output CSV.
  std::ofstream file_out;
  if (opt.output_path != "-") {
    file_out.open(opt.output_path, std::ios::binary);
    if (!file_out) {
      fmt::print(stderr, "bbx-fuse: cannot write '{}'\n", opt.output_path);
      return output_error;
    }
  } else {
    std::ios::sync_with_stdio(false);
  }
  std::ostream& out = opt.output_path == "-" ? std::cout : file_out;
  std::optional<bbx::fusion::FusionResult> fused;
  {
    bbx::fusion::OrientationCsvWriter writer(out);
    try {
      fused = bbx::fusion::fuse(samples, params,
                                 [&writer](const bbx::fusion::OrientationSample& s) { writer.write(s); });
    } catch (const std::exception& e) {
      // fuse() checks everything before the first output sample; drop the header-only file.
      const bool bad_input = dynamic_cast<const std::invalid_argument*>(&e) != nullptr;
      fmt::print(stderr, "bbx-fuse: {}: {}\n", opt.input_path, e.what());
      if (opt.output_path != "-") {
        file_out.close();
        std::error_code ec;
        std::filesystem::remove(opt.output_path, ec);
      }
      return bad_input ? input_error : processing;
    }
    writer.finish();
  }
  const bbx::fusion::FusionResult& result = *fused;
  out.flush();
  if (opt.output_path != "-") file_out.close();
  if (!out) {
    fmt::print(stderr, "bbx-fuse: error writing '{}'\n", opt.output_path);
    return output_error;
  }
  if (result.period_estimate && result.period_estimate->irregular_steps > 0)
    warn(fmt::format("{} of {} time steps differ from the sample period {} s by more than 1 % "
                     "(min {} s, max {} s); they were integrated with the nominal period",
                     result.period_estimate->irregular_steps, result.period_estimate->steps,
                     result.sample_period_s, result.period_estimate->min_step_s,
                     result.period_estimate->max_step_s));
  if (result.skipped_zero_accel + result.skipped_zero_mag > 0)
    warn(fmt::format("{} samples with zero accel and {} with zero mag were skipped (state held)",
                     result.skipped_zero_accel, result.skipped_zero_mag));

  // Sidecar JSON: provenance and every parameter that shaped the output (keys sorted, so the
  // same run gives the same bytes).
  std::string meta_path = opt.meta_path;
  if (meta_path.empty() && opt.output_path != "-") meta_path = default_meta_path(opt.output_path);
  if (meta_path.empty()) return ok;
  nlohmann::json meta;
  meta["tool"] = "bbx-fuse";
  meta["bbx_version"] = bbx::version_string;
  meta["git_hash"] = bbx::git_hash;
  input_meta["path"] = opt.input_path;
  input_meta["sha256"] = input_sha256.get();
  input_meta["samples"] = samples.size();
  meta["input"] = input_meta;
  nlohmann::json p;
  p["mode"] = marg ? "marg" : "imu";
  p["beta"] = params.madgwick.beta;
  p["init"] = opt.init;
  p["alignment"] = {
      {"name", opt.alignment == "seed" || opt.alignment == "none" ? opt.alignment : "matrix"},
      {"f_from_mpu", matrix_json(params.alignment.f_from_mpu)},
      {"f_from_mag", matrix_json(params.alignment.f_from_mag)}};
  p["sample_period_s"] = result.sample_period_s;
  p["sample_period_source"] = opt.sample_period_s ? "option"
                              : (dump && dump->imu.sample_period_s)
                                  ? "dump declaration"
                                  : "time base (median step of t_s)";
  if (params.init == bbx::fusion::InitMode::ecompass)
    p["ecompass"] = {{"window_s", params.ecompass.window_s},
                     {"max_gyro_rads", params.ecompass.max_gyro_rads},
                     {"max_accel_norm_rel_std", params.ecompass.max_accel_norm_rel_std},
                     {"min_accel_mag_angle_deg", params.ecompass.min_accel_mag_angle_deg}};
  meta["parameters"] = p;
  meta["calibration"] = calib_meta;
  if (result.period_estimate)
    meta["time_base"] = {{"steps", result.period_estimate->steps},
                         {"min_step_s", result.period_estimate->min_step_s},
                         {"max_step_s", result.period_estimate->max_step_s},
                         {"irregular_steps", result.period_estimate->irregular_steps},
                         {"non_increasing_steps", result.period_estimate->non_increasing_steps}};
  const auto& q0 = result.initial_state.nwu_from_f;
  meta["initial_quaternion_wxyz"] = {q0.w(), q0.x(), q0.y(), q0.z()};
  if (result.ecompass)
    meta["ecompass_init"] = {{"samples_used", result.ecompass->samples_used},
                             {"max_gyro_rads", result.ecompass->max_gyro_rads},
                             {"accel_norm_rel_std", result.ecompass->accel_norm_rel_std},
                             {"accel_mag_angle_deg", result.ecompass->accel_mag_angle_deg}};
  meta["skipped_updates"] = {{"zero_accel", result.skipped_zero_accel},
                             {"zero_mag", result.skipped_zero_mag}};
  meta["output"] = {
      {"columns", bbx::fusion::orientation_csv_header},
      {"quaternion",
       "nwu_from_f (Hamilton, w x y z): rotates frame-F coordinates into nwu (x magnetic north, "
       "y west, z up); docs/conventions.md"},
      {"euler",
       "quatern2euler(quaternConj(q)) in degrees: nwu_from_f = Rz(yaw) Ry(pitch) Rx(roll)"}};
  meta["warnings"] = warnings;
  std::ofstream meta_out(meta_path, std::ios::binary);
  meta_out << meta.dump(2) << '\n';
  meta_out.close();
  if (!meta_out) {
    fmt::print(stderr, "bbx-fuse: cannot write '{}'\n", meta_path);
    return output_error;
  }
  return ok;
}
