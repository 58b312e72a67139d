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
#include <bbx/parse/imu_csv.hpp>
#include <bbx/platform/prefetcher.hpp>
#include <bbx/platform/worker_threads.hpp>
#include <bbx/version.hpp>

namespace bbx::fusion {

namespace {

using io::ExitCode;
using io::Failure;
using ojson = nlohmann::json;  // keys sorted: the same run gives the same bytes

ojson matrix_json(const Eigen::Matrix3d& m) {
  ojson rows = ojson::array();
  for (int r = 0; r < 3; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2)});
  return rows;
}
ojson vector_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// bbx provenance: a dump, or an imu.csv written by bbx-parse (header on line 1, provenance in
// parse-report.json): bbx-parse's own full header, whose sram_address and line columns no
// foreign logger writes.
bool has_bbx_provenance(const io::Input& in, bool is_dump) {
  const std::string_view text(in.bytes);
  if (is_dump) return true;
  const std::string_view header = text.substr(0, text.find('\n'));
  return header.starts_with("index,t_s,ax_mps2,") && header.ends_with(",flags,sram_address,line");
}

void throw_if_too_few(const io::Input& input, std::size_t samples) {
  if (samples < 2)
    throw Failure(ExitCode::invalid, fmt::format("{}: {} samples, need at least 2", input.name, samples));
}

struct Samples {
  std::vector<imu::ImuSample> samples;
  std::optional<parse::ParseResult> dump;
  ojson meta;
};

void check_columns(const io::Input& input, const parse::ImuCsvColumns& has, bool marg) {
  const auto need = [&](bool present, std::string_view columns) {
    if (!present) throw Failure(ExitCode::invalid, fmt::format("{}:1:0: the CSV has no {} column(s)", input.name, columns));
  };
  need(has.t_s, "t_s");
  need(has.accel_si, "ax_mps2,ay_mps2,az_mps2");
  need(has.gyro_si, "gx_rads,gy_rads,gz_rads");
  if (marg) need(has.mag_si, "mx_uT,my_uT,mz_uT (or give --imu)");
}

// Each sample's `line` becomes its line in this CSV (the line the fusion messages name), `index`
// its row number when the CSV has no index column.
void number_rows(std::span<imu::ImuSample> rows, std::size_t first_row, const parse::ImuCsvColumns& has) {
  for (std::size_t i = 0; i < rows.size(); ++i) {
    rows[i].line = parse::ImuCsvTable::csv_line(first_row + i);
    if (!has.index) rows[i].index = static_cast<std::uint32_t>(first_row + i);
  }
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
  check_columns(input, table.has, marg);
  number_rows(table.samples, 0, table.has);
  return std::move(table.samples);
}

// An imu.csv fused as it is read (not held whole): the rows parsed and calibrated a block at a
// time on a worker thread (platform::Prefetcher), ahead of the filter and, at the start, beside
// the pass over the t_s column (the sample period is the median of every step). The same
// samples in the same order as read_csv_samples, the same errors.
struct CsvStream {
  FusionResult fused;
  SamplePeriodEstimate steps;
  std::size_t samples = 0;
};

constexpr std::size_t stream_block_rows = 4096;  // ~0.5 MB of samples: stays in cache
constexpr std::size_t stream_blocks_ahead = 32;  // 16 MB: the worker parses on during the t_s pass

CsvStream fuse_csv_stream(const io::Input& input, parse::ImuCsvReader& reader,
                          const std::optional<calib::ImuModel>& model, FuseParams params,
                          std::ostream& out) {
  std::size_t row = 0;
  const parse::ImuCsvColumns has = reader.has();
  platform::Prefetcher<std::vector<imu::ImuSample>> blocks(
      [&](std::vector<imu::ImuSample>& block) {
        if (!reader.read(block, stream_block_rows)) return false;
        number_rows(block, row, has);
        row += block.size();
        if (model)
          for (auto& s : block) s = model->apply(s);
        return true;
      },
      std::min(1u, platform::worker_threads()), stream_blocks_ahead);
  CsvStream stream;
  const auto t_s = reader.t_s_column();
  if (!t_s) {  // a bad t_s cell: the rows before it are read, then read() names it
    while (blocks.next() != nullptr) {}
    throw std::logic_error("the t_s pass rejected a row that the reader accepts");
  }
  stream.samples = t_s->size();
  throw_if_too_few(input, stream.samples);
  stream.steps = estimate_sample_period(*t_s);
  if (!params.sample_period_s) params.sample_period_s = stream.steps.sample_period_s;
  OrientationCsvWriter writer(out);
  stream.fused = fuse_blocks(
      [&blocks]() -> std::span<const imu::ImuSample> {
        const auto* block = blocks.next();
        return block ? std::span<const imu::ImuSample>(*block) : std::span<const imu::ImuSample>{};
      },
      params, [&writer](const OrientationSample& s) { writer.write(s); });
  writer.finish();
  return stream;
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
  throw_if_too_few(input, s.samples.size());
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

FuseInputResult fuse_input(const io::Input& input, const io::Input* calibration_file,
                           const FuseInputParams& params, std::ostream& out) {
  FuseInputResult result;
  auto& warnings = result.warnings;
  FuseParams fp = params.fuse;
  const bool marg = fp.mode == FusionMode::marg;
  const bool is_dump = params.input_format == "dump" ||
                       (params.input_format == "auto" && input.kind == io::FileKind::dump);
  if (params.input_format == "auto" && !is_dump && input.kind != io::FileKind::imu_csv)
    throw Failure(ExitCode::invalid, fmt::format("{}: is {}, expected a dump or an imu.csv", input.name,
                                                 io::to_string(input.kind)));
  std::string alignment_name = params.alignment;
  if (alignment_name.empty()) {
    if (!has_bbx_provenance(input, is_dump))
      throw Failure(ExitCode::usage, input.name + ": the CSV carries no bbx provenance, so the seed "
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
  // whole anyway.
  std::optional<parse::ImuCsvReader> csv;
  Samples in;
  if (!is_dump && !params.compare) {
    try {
      csv.emplace(input.bytes, input.name);
    } catch (const parse::CsvError& e) {
      throw Failure(ExitCode::invalid, e.what());
    }
    check_columns(input, csv->has(), marg);
    in.meta = {{"format", "imu.csv"}};
  } else {
    in = read_samples(input, is_dump, marg, warnings);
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

  std::optional<CsvStream> streamed;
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
        streamed = fuse_csv_stream(input, *csv, model, fp, out);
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
      throw Failure(ExitCode::invalid, input.name + ": " + e.what());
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
  in.meta["path"] = input.name;
  in.meta["sha256"] = input.sha256;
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

}  // namespace bbx::fusion
