#include <bbx/fusion/fuse_input.hpp>

#include <bbx/fusion/compare_csv.hpp>

#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include <bbx/calib/command.hpp>
#include <bbx/calib/imu_model.hpp>
#include <bbx/fusion/orientation_csv.hpp>
#include <bbx/parse/damage.hpp>
#include <bbx/parse/dump.hpp>
#include <bbx/io/input_file.hpp>
#include <bbx/parse/imu_csv.hpp>
#include <bbx/version.hpp>

#include "csv_stream.hpp"

namespace bbx::fusion {

namespace {

using detail::number_rows;
using detail::throw_if_too_few;
using io::ExitCode;
using io::Failure;
using ojson = nlohmann::json;  // keys sorted: the same run gives the same bytes

ojson matrix_json(const Eigen::Matrix3d& m) {
  ojson rows = ojson::array();
  for (int r = 0; r < 3; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2)});
  return rows;
}
ojson vector_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// Line 1 of the file's head without its line end; complete = false when the head ends first.
struct FirstLine {
  std::string_view text;
  bool complete = false;
};

FirstLine first_line(std::string_view head) {
  const std::size_t end = head.find('\n');
  if (end == std::string_view::npos) return {head, false};
  std::string_view line = head.substr(0, end);
  if (line.ends_with('\r')) line.remove_suffix(1);
  return {line, true};
}

// bbx provenance: a dump, or an imu.csv written by bbx-parse (header on line 1, provenance in
// parse-report.json): bbx-parse's own full header, whose sram_address and line columns no
// foreign logger writes.
bool has_bbx_provenance(std::string_view head, bool is_dump) {
  if (is_dump) return true;
  const std::string_view header = first_line(head).text;
  return header.starts_with("index,t_s,ax_mps2,") && header.ends_with(",flags,sram_address,line");
}

struct Samples {
  std::vector<imu::ImuSample> samples;
  std::optional<parse::ParseResult> dump;
  ojson meta;
};

void check_columns(const std::string& name, const parse::ImuCsvColumns& has, bool marg) {
  const auto need = [&](bool present, std::string_view columns) {
    if (!present) throw Failure(ExitCode::invalid, fmt::format("{}:1:0: the CSV has no {} column(s)", name, columns));
  };
  need(has.t_s, "t_s");
  need(has.accel_si, "ax_mps2,ay_mps2,az_mps2");
  need(has.gyro_si, "gx_rads,gy_rads,gz_rads");
  if (marg) need(has.mag_si, "mx_uT,my_uT,mz_uT (or give --imu)");
}

// The one imu.csv reader (bbx/parse/imu_csv.hpp); a CsvError becomes an invalid-input Failure
// naming the file, line and column.
std::vector<imu::ImuSample> read_csv_samples(const io::Input& input, bool marg) {
  parse::ImuCsvTable table;
  try {
    table = parse::read_imu_csv(input.bytes, input.name);
  } catch (const parse::CsvError& e) {
    throw Failure(ExitCode::invalid, e.what());
  }
  check_columns(input.name, table.has, marg);
  number_rows(table.samples, 0, table.has);
  return std::move(table.samples);
}

Samples read_samples(const io::Input& input, bool is_dump, bool marg, std::vector<std::string>& warnings) {
  Samples s;
  s.meta = {{"format", "imu.csv"}};
  if (is_dump) {
    parse::ParseOptions popt;
    popt.source_name = input.name;
    popt.input_sha256 = input.sha256;  // hashed once, on read
    s.dump = parse::parse_dump(input.bytes, popt);
    const auto& d = *s.dump;
    if (!d.is_dump) throw Failure(ExitCode::invalid, input.name + ": not a bbx dump");
    for (auto& w : parse::damage_warnings(d, "fused")) warnings.push_back(std::move(w));
    if (d.imu.missing_samples > 0)
      warnings.emplace_back("the filter steps over the missing samples with the nominal period");
    s.samples = d.imu.samples;
    s.meta = {{"format", "dump"}, {"parse_errors", d.error_count()},
              {"parse_warnings", d.warning_count()}, {"missing_samples", d.imu.missing_samples}};
  } else {
    s.samples = read_csv_samples(input, marg);
  }
  throw_if_too_few(input.name, s.samples.size());
  return s;
}

}  // namespace

std::optional<Alignment> parse_alignment(const std::string& text) {
  if (text == "seed") return Alignment::seed();
  if (text == "none") return Alignment::none();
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
  return Alignment::from_f_from_mpu(m);
}

// What fuse_input reads: an input in memory, or a file opened and not read yet (read whole, or
// in two passes when it is a regular file and a streamed imu.csv).
struct Source {
  const std::string& name;
  io::FileKind kind;
  std::string_view head;
  std::uint64_t size = 0;
  const io::Input* whole = nullptr;
  io::InputFile* file = nullptr;
};

// A streamed imu.csv: a reader for the t_s pass and one for the rows, over the bytes in memory or
// over two passes of the file (only the fused pass is hashed: the t_s pass is checked against it).
class CsvPasses {
 public:
  CsvPasses(const io::Input* whole, io::InputFile* file) : whole_(whole), file_(file) {}
  parse::ImuCsvReader& open(bool fused_pass) {
    std::optional<parse::ImuCsvReader>& reader = fused_pass ? rows_ : times_;
    const std::string& name = whole_ ? whole_->name : file_->name();
    try {
      if (whole_) {
        reader.emplace(whole_->bytes, name);
      } else {
        io::InputPass& pass = (fused_pass ? rows_pass_ : times_pass_).emplace(file_->pass(fused_pass));
        reader.emplace([&pass] { return pass.next(); }, name);
      }
    } catch (const parse::CsvError& e) {
      throw Failure(ExitCode::invalid, e.what());
    }
    return *reader;
  }
  /// The SHA-256 of the fused bytes, once the rows reader is at the end.
  std::string sha256() { return whole_ ? whole_->sha256 : rows_pass_->hex_digest(); }

 private:
  const io::Input* whole_;
  io::InputFile* file_;
  std::optional<io::InputPass> times_pass_, rows_pass_;
  std::optional<parse::ImuCsvReader> times_, rows_;
};

FuseInputResult fuse_source(const Source& source, const io::Input* calibration_file, const FuseInputParams& params,
                            std::ostream& out) {
  const std::string& name = source.name;
  FuseInputResult result;
  auto& warnings = result.warnings;
  FuseParams fp = params.fuse;
  const bool marg = fp.mode == FusionMode::marg;
  const bool is_dump = params.input_format == "dump" ||
                       (params.input_format == "auto" && source.kind == io::FileKind::dump);
  if (params.input_format == "auto" && !is_dump && source.kind != io::FileKind::imu_csv)
    throw Failure(ExitCode::invalid, fmt::format("{}: is {}, expected a dump or an imu.csv", name,
                                                 io::to_string(source.kind)));
  std::string alignment_name = params.alignment;
  if (alignment_name.empty()) {
    if (!has_bbx_provenance(source.head, is_dump))
      throw Failure(ExitCode::usage, name + ": the CSV carries no bbx provenance, so the seed "
                                                  "alignment cannot be assumed: give --alignment");
    alignment_name = "seed";
  }
  const auto alignment = parse_alignment(alignment_name);
  if (!alignment)
    throw Failure(ExitCode::usage, "--alignment '" + alignment_name + "': expected seed, none or 9 numbers");
  fp.alignment = *alignment;
  fp.sample_period_s = params.sample_period_s;
  if (const auto reasons = fp.validate(); !reasons.empty()) throw Failure(ExitCode::usage, reasons.front());
  if (params.gyro_bias_from_dump && !is_dump)
    throw Failure(ExitCode::usage, "--gyro-bias-from-dump needs a dump as input");

  // An imu.csv is streamed unless every filter runs (--compare holds the log); a dump is parsed
  // whole anyway. A file is read whole unless it is streamed and can be read twice.
  const bool stream = !is_dump && !params.compare;
  std::optional<io::Input> read_whole;
  const io::Input* whole = source.whole;
  if (!whole && (!stream || !source.file->has_passes())) whole = &read_whole.emplace(source.file->read_whole());
  std::optional<CsvPasses> csv;
  parse::ImuCsvReader* rows = nullptr;
  Samples in;
  if (stream) {
    rows = &csv.emplace(whole, source.file).open(true);
    // The header the file was classified by (and its provenance judged) is the one fused.
    const auto line = first_line(source.head);
    if (line.complete ? rows->header() != line.text : !rows->header().starts_with(line.text))
      throw Failure(ExitCode::unreadable, name + ": changed while it was read: the header differs from "
                                                 "the one read when it was opened; nothing processed");
    check_columns(name, rows->has(), marg);
    in.meta = {{"format", "imu.csv"}};
  } else {
    in = read_samples(*whole, is_dump, marg, warnings);
  }
  if (!fp.sample_period_s && in.dump && in.dump->imu.sample_period_s)
    fp.sample_period_s = in.dump->imu.sample_period_s;  // the period the dump declares

  // Calibration: bbx::calib reads (validity rules applied) and applies it.
  calib::Calibration cal;
  ojson calib_meta;
  if (calibration_file) {
    cal = calib::read_calibration_input(*calibration_file);
    calib_meta["path"] = calibration_file->name;
    calib_meta["sha256"] = calibration_file->sha256;
    calib_meta["file_provenance"] = {{"tool", cal.provenance.tool}, {"tool_version", cal.provenance.tool_version},
                                     {"created_utc", cal.provenance.created_utc},
                                     {"input_sha256", cal.provenance.input_sha256},
                                     {"forced", cal.provenance.forced}};
    if (cal.provenance.forced)
      warnings.emplace_back("the calibration file was written with --force despite failed quality gates");
  } else {
    warnings.push_back(std::string("NO CALIBRATION FILE (--calib): accelerometer offset/scale and "
                                   "magnetometer hard/soft iron") +
                       (params.gyro_bias_from_dump ? "" : " and gyro bias") +
                       " are uncorrected; orientation, heading above all, may be wrong");
  }
  std::string gyro_source = cal.gyro.calibrated ? "calibration file" : "none";
  if (params.gyro_bias_from_dump) {
    if (cal.gyro.calibrated) warnings.emplace_back("the dump's power-on gyro bias replaces the calibration file's gyro bias");
    cal.gyro.calibrated = true;
    cal.gyro.bias_rads = calib::poweron_gyro_bias_rads(*in.dump);
    gyro_source = "dump power-on calibration averages";
  }
  if (calibration_file) {
    if (!cal.gyro.calibrated) warnings.emplace_back("the calibration has no gyro bias: gyro uncorrected");
    if (!cal.accel.calibrated) warnings.emplace_back("the calibration has no accelerometer model: accelerometer uncorrected");
    if (marg && !cal.mag.calibrated)
      warnings.emplace_back("the calibration has no magnetometer model: MARG uses an uncorrected magnetometer");
  }
  const bool calibrate = calibration_file != nullptr || params.gyro_bias_from_dump;
  calib_meta["applied"] = calibrate;
  calib_meta["gyro"] = {{"calibrated", cal.gyro.calibrated}, {"source", gyro_source},
                        {"bias_rads", vector_json(cal.gyro.bias_rads)}};
  calib_meta["accel"] = {{"calibrated", cal.accel.calibrated}, {"offset_mps2", vector_json(cal.accel.offset_mps2)},
                         {"matrix", matrix_json(cal.accel.matrix)}};
  calib_meta["mag"] = {{"calibrated", cal.mag.calibrated}, {"hard_iron_uT", vector_json(cal.mag.hard_iron_uT)},
                       {"soft_iron", matrix_json(cal.mag.soft_iron)}};
  std::optional<calib::ImuModel> model;
  if (calibrate) model.emplace(cal);
  if (model)
    for (auto& s : in.samples) s = model->apply(s);  // in place: a long log is not held twice

  std::optional<detail::CsvStream> streamed;
  const FusionResult fused = [&] {
    try {
      if (params.compare) {
        FilterComparison c = compare_filters(in.samples, fp);
        write_compare_csv(out, c);
        for (std::size_t i = 0; i < c.filters.size(); ++i)
          if (c.filters[i] == fp.filter) return std::move(c.runs[i]);
        throw std::logic_error("the selected filter is not among the compared ones");
      }
      if (csv) {
        streamed = detail::fuse_csv_stream(name, csv->open(false), *rows, source.size, model, fp, out);
        return std::move(streamed->fused);
      }
      OrientationCsvWriter writer(out);
      FusionResult r = fuse(in.samples, fp, [&writer](const OrientationSample& s) { writer.write(s); });
      writer.finish();
      return r;
    } catch (const Failure&) {
      throw;
    } catch (const parse::CsvError& e) {  // a streamed row: as read_csv_samples reports it
      throw Failure(ExitCode::invalid, e.what());
    } catch (const std::exception& e) {
      throw Failure(ExitCode::invalid, name + ": " + e.what());
    }
  }();
  const std::size_t sample_count = streamed ? streamed->samples : in.samples.size();
  const SamplePeriodEstimate steps = streamed   ? streamed->steps
                                     : fused.period_estimate ? *fused.period_estimate : [&] {
    std::vector<double> t_s(in.samples.size());
    for (std::size_t k = 0; k < t_s.size(); ++k) t_s[k] = in.samples[k].t_s;
    return estimate_sample_period(t_s);
  }();
  if (steps.irregular_steps > 0)
    warnings.push_back(fmt::format("{} of {} time steps differ from the sample period {} s by more than 1 % "
                                   "(min {} s, max {} s); they were integrated with the nominal period",
                                   steps.irregular_steps, steps.steps, fused.sample_period_s,
                                   steps.min_step_s, steps.max_step_s));
  if (fused.skipped_zero_accel + fused.skipped_zero_mag > 0)
    warnings.push_back(fmt::format("{} samples with zero accel and {} with zero mag were skipped (state held)",
                                   fused.skipped_zero_accel, fused.skipped_zero_mag));

  // Sidecar: provenance and every parameter that shaped the output.
  ojson& meta = result.sidecar;
  meta["tool"] = "bbx-fuse";
  meta["bbx_version"] = bbx::version_string;
  meta["git_hash"] = bbx::git_hash;
  in.meta["path"] = name;
  in.meta["sha256"] = csv ? csv->sha256() : whole->sha256;
  in.meta["samples"] = sample_count;
  meta["input"] = in.meta;
  ojson p;
  p["mode"] = marg ? "marg" : "imu";
  p["filter"] = filter_name(fp.filter);
  p["compare"] = params.compare;
  p["beta"] = fp.madgwick.beta;
  p["init"] = fp.init == InitMode::ecompass ? "ecompass" : "identity";
  p["alignment"] = {{"name", alignment_name == "seed" || alignment_name == "none" ? alignment_name : "matrix"},
                    {"f_from_mpu", matrix_json(fp.alignment.f_from_mpu)},
                    {"f_from_mag", matrix_json(fp.alignment.f_from_mag)}};
  p["sample_period_s"] = fused.sample_period_s;
  p["sample_period_source"] = params.sample_period_s ? "option"
                              : (in.dump && in.dump->imu.sample_period_s) ? "dump declaration"
                                                                          : "time base (median step of t_s)";
  if (fp.init == InitMode::ecompass)
    p["ecompass"] = {{"window_s", fp.ecompass.window_s}, {"max_gyro_rads", fp.ecompass.max_gyro_rads},
                     {"max_accel_norm_rel_std", fp.ecompass.max_accel_norm_rel_std},
                     {"min_accel_mag_angle_deg", fp.ecompass.min_accel_mag_angle_deg}};
  meta["parameters"] = p;
  meta["calibration"] = calib_meta;
  meta["time_base"] = {{"steps", steps.steps}, {"min_step_s", steps.min_step_s}, {"max_step_s", steps.max_step_s},
                       {"irregular_steps", steps.irregular_steps},
                       {"non_increasing_steps", steps.non_increasing_steps}};
  const auto& q0 = fused.initial_state.nwu_from_f;
  meta["initial_quaternion_wxyz"] = {q0.w(), q0.x(), q0.y(), q0.z()};
  if (fused.ecompass)
    meta["ecompass_init"] = {{"samples_used", fused.ecompass->samples_used},
                             {"max_gyro_rads", fused.ecompass->max_gyro_rads},
                             {"accel_norm_rel_std", fused.ecompass->accel_norm_rel_std},
                             {"accel_mag_angle_deg", fused.ecompass->accel_mag_angle_deg}};
  meta["skipped_updates"] = {{"zero_accel", fused.skipped_zero_accel}, {"zero_mag", fused.skipped_zero_mag}};
  meta["output"] = {{"columns", orientation_csv_header},
                    {"quaternion", "nwu_from_f (Hamilton, w x y z): rotates frame-F coordinates into nwu (x "
                                   "magnetic north, y west, z up); docs/conventions.md"},
                    {"euler", "quatern2euler(quaternConj(q)) in degrees: nwu_from_f = Rz(yaw) Ry(pitch) Rx(roll)"}};
  meta["warnings"] = warnings;
  result.samples = sample_count;
  return result;
}

FuseInputResult fuse_input(const io::Input& input, const io::Input* calibration, const FuseInputParams& params,
                           std::ostream& out) {
  return fuse_source({input.name, input.kind, input.bytes, input.bytes.size(), &input, nullptr}, calibration, params,
                     out);
}

FuseInputResult fuse_input(io::InputFile& input, const io::Input* calibration, const FuseInputParams& params,
                           std::ostream& out) {
  return fuse_source({input.name(), input.kind(), input.head(), input.size(), nullptr, &input}, calibration,
                     params, out);
}

}  // namespace bbx::fusion
