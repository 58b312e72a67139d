// bbx-calib: self-tests and sensor calibration of a black-box dump or a CSV capture.
// Thin front end: options -> Params, call libs/calib, print, choose the exit code.
// Exit codes (docs/calibration-file.md, "bbx-calib"):
//   0 done; 2 usage or input error; 3 refused by a quality gate (nothing written, unless
//   --force); 4 a self-test failed or the drift check asks for recalibration; 5 output error.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <bbx/calib/accel_fit.hpp>
#include <bbx/calib/calibration_file.hpp>
#include <bbx/calib/drift_check.hpp>
#include <bbx/calib/dump_inputs.hpp>
#include <bbx/calib/gyro_fit.hpp>
#include <bbx/calib/imu_model.hpp>
#include <bbx/calib/mag_fit.hpp>
#include <bbx/calib/mag_quality.hpp>
#include <bbx/calib/matlab_files.hpp>
#include <bbx/calib/self_test.hpp>
#include <bbx/calib/static_detector.hpp>
#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>
#include <bbx/parse/sha256.hpp>
#include <bbx/version.hpp>

#include "inputs.hpp"
#include "report.hpp"

namespace {

using namespace bbx;
using namespace bbx::calib_app;

constexpr int exit_ok = 0;
constexpr int exit_usage = 2;
constexpr int exit_refused = 3;
constexpr int exit_selftest = 4;
constexpr int exit_output = 5;

struct Options {
  std::string input;
  std::string output;
  std::string base;
  std::string calib_file;
  std::string gyro_method = "mean";
  std::string accel_method = "lsq";
  std::string mag_method = "auto";
  std::string date;
  bool json = false;
  bool force = false;
  calib::CsvInputParams csv;
  double gravity_mps2 = imu::standard_gravity_mps2;
  double expected_field_uT = 0.0;  // 0: not given
  // import/export
  std::string acel_txt, giro_txt, mag_txt, out_dir;
};

std::string now_utc(const std::string& override_date) {
  if (!override_date.empty()) return override_date;
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

calib::Calibration start_calibration(const Options& o, const std::string& command) {
  calib::Calibration c;
  if (!o.base.empty()) {
    std::ifstream f(o.base);
    if (!f) throw std::runtime_error("cannot open --base " + o.base);
    c = calib::read_calibration(f);
  }
  c.provenance.tool = "bbx-calib";
  c.provenance.tool_version = bbx::version_string;
  c.provenance.git_hash = bbx::git_hash;
  c.provenance.created_utc = now_utc(o.date);
  c.provenance.command = command;
  c.provenance.forced = o.force;
  return c;
}

int write_output(const Options& o, const calib::Calibration& c, bool gates_ok) {
  if (!gates_ok && !o.force) {
    std::fprintf(stderr, "bbx-calib: refused: a quality gate failed (see above); nothing written. "
                         "Collect the data the gate asks for, or pass --force.\n");
    return exit_refused;
  }
  const std::string text = calib::write_calibration(c);
  if (o.json) std::fputs(text.c_str(), stdout);
  if (!o.output.empty()) {
    std::ofstream f(o.output, std::ios::binary);
    f << text;
    if (!f) {
      std::fprintf(stderr, "bbx-calib: cannot write %s\n", o.output.c_str());
      return exit_output;
    }
    if (!o.json) fmt::print("wrote {}\n", o.output);
  }
  return exit_ok;
}

void set_input(calib::Calibration& c, const Input& in) {
  c.provenance.input_path = in.path;
  c.provenance.input_sha256 = in.sha256;
}

void print(const Options& o, const std::string& s) {
  if (!o.json) std::fputs(s.c_str(), stdout);
}

std::string failed_names(const calib::FitReport& r) {
  std::string s;
  for (const auto& g : calib::failed_gates(r.gates)) s += (s.empty() ? "" : ", ") + g.name;
  return s;
}

// ---- subcommands ----

int run_gyro(const Options& o) {
  const Input in = load_input(o.input, o.csv);
  if (!in.table.has_gyro) throw std::runtime_error(o.input + ": no gyro samples/columns");
  const auto g = gyro_of(in);
  const auto a = in.table.has_accel ? accel_of(in) : std::vector<Eigen::Vector3d>{};
  calib::GyroBiasResult r;
  if (o.gyro_method == "mean") {
    r = calib::fit_gyro_bias(g, a);
  } else if (o.gyro_method == "static-intervals") {
    r = calib::fit_gyro_bias_static_intervals(g, a);
  } else {
    throw std::invalid_argument("gyro --method must be mean or static-intervals");
  }
  calib::Calibration c = start_calibration(o, "gyro --method " + o.gyro_method);
  set_input(c, in);
  c.gyro.calibrated = true;
  c.gyro.bias_rads = r.bias_rads;
  c.gyro.report = r.report;
  print(o, "bbx-calib gyro\n" + format_calibration(c));
  return write_output(o, c, r.report.passed());
}

std::vector<Eigen::Vector3d> static_pose_means(const Input& in) {
  const auto g = gyro_of(in);
  const auto a = accel_of(in);
  const auto det = in.table.has_gyro ? calib::detect_static_intervals(g, a)
                                     : calib::detect_static_intervals(a, a);
  std::vector<Eigen::Vector3d> out;
  for (const auto& iv : det.intervals) out.push_back(iv.accel_mean_mps2);
  return out;
}

int run_accel(const Options& o) {
  const Input in = load_input(o.input, o.csv);
  if (!in.table.has_accel) throw std::runtime_error(o.input + ": no accel samples/columns");
  calib::AccelFitParams p;
  p.gravity_mps2 = o.gravity_mps2;
  const auto poses = static_pose_means(in);
  calib::AccelFitResult r;
  if (o.accel_method == "six-point") {
    const auto six = calib::six_point_from_poses(poses);
    if (!six) {
      std::fprintf(stderr, "bbx-calib: refused: gate accel.six_point.poses: the capture lacks one of "
                           "the six axis-up/axis-down static poses (%zu static poses found)\n",
                   poses.size());
      return exit_refused;
    }
    r = calib::fit_accel_six_point(*six, p);
  } else if (o.accel_method == "lsq" || o.accel_method == "axis" || o.accel_method == "misalignment") {
    p.model = o.accel_method == "lsq" ? "auto" : o.accel_method;
    r = calib::fit_accel_lsq(poses, p);
  } else {
    throw std::invalid_argument("accel --method must be six-point, lsq, axis or misalignment");
  }
  r.report.quality["static_poses"] = static_cast<double>(poses.size());
  calib::Calibration c = start_calibration(o, "accel --method " + o.accel_method);
  set_input(c, in);
  c.accel.calibrated = true;
  c.accel.offset_mps2 = r.offset_mps2;
  c.accel.matrix = r.matrix;
  c.accel.report = r.report;
  print(o, "bbx-calib accel\n" + format_calibration(c));
  return write_output(o, c, r.report.passed());
}

calib::MagFitParams mag_params(const Options& o) {
  calib::MagFitParams p;
  if (o.expected_field_uT > 0.0) p.expected_field_uT = o.expected_field_uT;
  return p;
}

int run_mag(const Options& o) {
  const Input in = load_input(o.input, o.csv);
  if (!in.table.has_mag) throw std::runtime_error(o.input + ": no mag samples/columns");
  const auto h = mag_of(in);
  const calib::MagFitParams p = mag_params(o);
  calib::MagFitResult r;
  if (o.mag_method == "minmax") {
    r = calib::fit_mag_minmax(h, p);
  } else if (o.mag_method == "lq") {
    r = calib::fit_mag_lq(h, p);
  } else if (o.mag_method == "2d") {
    r = calib::fit_mag_2d(h, p);
  } else if (o.mag_method == "eye" || o.mag_method == "diag" || o.mag_method == "sym" || o.mag_method == "auto") {
    r = calib::fit_mag_ellipsoid(h, o.mag_method, p);
  } else {
    throw std::invalid_argument("mag --method must be minmax, lq, eye, diag, sym, auto or 2d");
  }
  calib::Calibration c = start_calibration(o, "mag --method " + o.mag_method);
  set_input(c, in);
  c.mag.calibrated = true;
  c.mag.hard_iron_uT = r.hard_iron_uT;
  c.mag.soft_iron = r.soft_iron;
  c.mag.field_uT = r.field_uT;
  c.mag.report = r.report;
  print(o, "bbx-calib mag\n" + format_calibration(c));
  return write_output(o, c, r.report.passed());
}

struct SelfTests {
  std::optional<calib::ImuSelfTestResult> imu;
  std::optional<calib::MagSelfTestResult> mag;
  std::optional<calib::DriftResult> drift;
};

SelfTests self_tests(const Input& in, const calib::FactoryInputs& f, std::vector<std::string>& missing) {
  SelfTests s;
  if (f.imu_self_test) s.imu = calib::evaluate_imu_self_test(*f.imu_self_test);
  if (f.mag_self_test) s.mag = calib::evaluate_mag_self_test(*f.mag_self_test);
  const auto l = calib::poweron_averages(in.dump->poweron, &missing);
  if (f.averages && l) s.drift = calib::check_drift(*f.averages, *l);
  return s;
}

int self_test_exit(const SelfTests& s) {
  const bool fail = (s.imu && !s.imu->passed) || (s.mag && !s.mag->passed) ||
                    (s.drift && s.drift->recalibration_needed);
  return fail ? exit_selftest : exit_ok;
}

std::string format_self_tests(const SelfTests& s) {
  std::string out;
  if (s.imu) out += format_imu_self_test(*s.imu);
  if (s.mag) out += format_mag_self_test(*s.mag);
  if (s.drift) out += format_drift(*s.drift);
  return out;
}

Input load_dump(const Options& o) {
  Input in = load_input(o.input, o.csv);
  if (!in.is_dump) throw std::runtime_error(o.input + ": not a black-box dump");
  return in;
}

int run_selftest(const Options& o) {
  const Input in = load_dump(o);
  const calib::FactoryInputs f = calib::factory_inputs(in.dump->factory);
  std::vector<std::string> missing = f.missing;
  const SelfTests s = self_tests(in, f, missing);
  if (o.json) {
    nlohmann::ordered_json j;
    j["input_path"] = in.path;
    j["input_sha256"] = in.sha256;
    if (s.imu) j["imu"] = calib::to_json(*s.imu);
    if (s.mag) j["mag"] = calib::to_json(*s.mag);
    if (s.drift) j["drift"] = calib::to_json(*s.drift);
    j["missing_fields"] = missing;
    fmt::print("{}\n", j.dump(2));
  } else {
    fmt::print("bbx-calib selftest {}\n{}", in.path, format_self_tests(s));
    if (!missing.empty()) fmt::print("  missing fields: {}\n", fmt::join(missing, ", "));
  }
  if (!s.imu && !s.mag) {
    std::fprintf(stderr, "bbx-calib: the dump has no self-test record (#[f f]#)\n");
    return exit_usage;
  }
  return self_test_exit(s);
}

int run_factory(const Options& o) {
  const Input in = load_dump(o);
  const calib::FactoryInputs f = calib::factory_inputs(in.dump->factory);
  std::vector<std::string> missing = f.missing;
  const SelfTests s = self_tests(in, f, missing);
  calib::Calibration c = start_calibration(o, "factory");
  set_input(c, in);
  c.imu_self_test = s.imu;
  c.mag_self_test = s.mag;
  c.drift = s.drift;
  bool gates_ok = true;
  if (f.averages) {
    // CF_GX..GZ: mean of CF_QTD static samples (thesis 3.4.2 item 3: usable for the gyro bias).
    const auto lsb = imu::gyro_lsb_per_dps(f.averages->gyro_fs_code);
    if (lsb) {
      c.gyro.calibrated = true;
      c.gyro.bias_rads = f.averages->gyro_raw / *lsb * imu::rad_per_deg;
      c.gyro.report.method = "factory_mean";
      c.gyro.report.model = "bias";
      c.gyro.report.notes.emplace_back("mean of the factory record's static samples (CF_GX..CF_GZ)");
    }
  }
  if (f.six_point_mps2) {
    const calib::AccelFitResult a = calib::fit_accel_six_point(*f.six_point_mps2);
    c.accel.calibrated = true;
    c.accel.offset_mps2 = a.offset_mps2;
    c.accel.matrix = a.matrix;
    c.accel.report = a.report;
    c.accel.report.notes.emplace_back(
        "six-point from the factory record: only the vertical axis of each pose is stored, so "
        "the tilt check cannot see misaligned poses");
    gates_ok = gates_ok && a.report.passed();
  }
  if (f.mag_min_max_uT) {
    const calib::MagFitResult m = calib::fit_mag_minmax(*f.mag_min_max_uT, mag_params(o));
    c.mag.calibrated = true;
    c.mag.hard_iron_uT = m.hard_iron_uT;
    c.mag.soft_iron = m.soft_iron;
    c.mag.field_uT = m.field_uT;
    c.mag.report = m.report;
    c.mag.report.notes.emplace_back(
        "min/max from the factory record: six extremes only, no coverage or residual check possible");
    gates_ok = gates_ok && m.report.passed();
  }
  print(o, fmt::format("bbx-calib factory {}\n{}{}", in.path, format_self_tests(s), format_calibration(c)));
  if (!missing.empty()) print(o, fmt::format("  missing fields: {}\n", fmt::join(missing, ", ")));
  if (!gates_ok) {
    std::string names = failed_names(c.accel.report);
    const std::string mn = failed_names(c.mag.report);
    if (!mn.empty()) names += (names.empty() ? "" : ", ") + mn;
    std::fprintf(stderr, "bbx-calib: failed gates: %s\n", names.c_str());
  }
  const int w = write_output(o, c, gates_ok);
  if (w != exit_ok) return w;
  return self_test_exit(s);
}

int run_apply(const Options& o) {
  const Input in = load_input(o.input, o.csv);
  std::ifstream f(o.calib_file);
  if (!f) throw std::runtime_error("cannot open calibration " + o.calib_file);
  const calib::Calibration c = calib::read_calibration(f);
  const auto out = calib::apply_calibration(c, in.table.samples);
  const std::string text = "# bbx-calib apply: input " + in.path + " sha256 " + in.sha256 +
                           ", calibration " + o.calib_file + "; frames: accel/gyro mpu, mag mag\n" +
                           calib::write_sample_csv(out);
  if (o.output.empty() || o.output == "-") {
    std::fputs(text.c_str(), stdout);
    return exit_ok;
  }
  std::ofstream of(o.output, std::ios::binary);
  of << text;
  if (!of) {
    std::fprintf(stderr, "bbx-calib: cannot write %s\n", o.output.c_str());
    return exit_output;
  }
  std::fprintf(stderr, "wrote %s (%zu samples)\n", o.output.c_str(), out.size());
  return exit_ok;
}

int run_check(const Options& o) {
  const Input in = load_input(o.input, o.csv);
  std::ifstream f(o.calib_file);
  if (!f) throw std::runtime_error("cannot open calibration " + o.calib_file);
  const calib::Calibration c = calib::read_calibration(f);
  nlohmann::ordered_json j;
  j["input_path"] = in.path;
  j["input_sha256"] = in.sha256;
  j["calibration"] = o.calib_file;
  std::vector<calib::Gate> gates;
  std::string text = fmt::format("bbx-calib check {} with {}\n", in.path, o.calib_file);
  if (in.table.has_accel) {
    const auto poses = static_pose_means(in);
    const auto before = calib::accel_norm_error(poses, Eigen::Vector3d::Zero(),
                                                Eigen::Matrix3d::Identity(), o.gravity_mps2);
    const auto after = calib::accel_norm_error(poses, c.accel.offset_mps2, c.accel.matrix, o.gravity_mps2);
    j["accel"] = {{"static_poses", poses.size()},
                  {"norm_error_rms_before_mg", before.rms_mg},
                  {"norm_error_rms_after_mg", after.rms_mg},
                  {"norm_error_max_after_mg", after.max_abs_mg}};
    text += fmt::format("  accel: {} static intervals, |a|-g rms {:.2f} mg before, {:.2f} mg after "
                        "(max {:.2f} mg)\n", poses.size(), before.rms_mg, after.rms_mg, after.max_abs_mg);
    if (!poses.empty()) {
      gates.push_back(calib::gate_at_most("check.accel.residual", after.rms_mg, 20.0, "mg",
                                          "recalibrate the accelerometer"));
    }
  }
  if (in.table.has_gyro) {
    const auto g = gyro_of(in);
    const auto a = in.table.has_accel ? accel_of(in) : g;
    const auto det = calib::detect_static_intervals(g, a);
    double worst = 0.0;
    for (const auto& iv : det.intervals) {
      worst = std::max(worst, (iv.gyro_mean_rads - c.gyro.bias_rads).cwiseAbs().maxCoeff() / imu::rad_per_deg);
    }
    j["gyro"] = {{"static_intervals", det.intervals.size()}, {"static_rate_max_abs_dps", worst}};
    text += fmt::format("  gyro: {} static intervals, corrected rate max {:.4f} dps\n",
                        det.intervals.size(), worst);
    if (!det.intervals.empty()) {
      gates.push_back(calib::gate_at_most("check.gyro.static_rate", worst, 0.5, "dps",
                                          "the gyro bias moved: recalibrate it"));
    }
  }
  if (in.table.has_mag) {
    const auto h = mag_of(in);
    std::vector<Eigen::Vector3d> corr;
    double mean = 0.0;
    for (const auto& x : h) {
      corr.push_back(c.mag.soft_iron * (x - c.mag.hard_iron_uT));
      mean += corr.back().norm();
    }
    mean /= std::max<double>(1.0, static_cast<double>(h.size()));
    const double field = c.mag.field_uT.value_or(mean);
    const auto res = calib::radial_residual(h, c.mag.hard_iron_uT, c.mag.soft_iron, field);
    const double cov = calib::sphere_coverage(corr);
    j["mag"] = {{"samples", h.size()}, {"field_uT", field}, {"mean_corrected_uT", mean},
                {"residual_rms_percent", res.rms_percent}, {"coverage_fraction", cov}};
    text += fmt::format("  mag: {} samples, |corrected| mean {:.3f} uT vs field {:.3f} uT, residual "
                        "{:.2f} % rms, coverage {:.2f}\n", h.size(), mean, field, res.rms_percent, cov);
    if (!h.empty()) {
      gates.push_back(calib::gate_at_most("check.mag.residual", res.rms_percent, 5.0, "%",
                                          "the magnetic environment changed: recalibrate the magnetometer"));
    }
  }
  nlohmann::ordered_json ga = nlohmann::ordered_json::array();
  for (const auto& g : gates) {
    ga.push_back({{"name", g.name}, {"passed", g.passed}, {"value", g.value}, {"limit", g.limit}, {"unit", g.unit}});
    text += fmt::format("  gate {:<26} {} {:.4g} {} {:.4g} {}\n", g.name, g.passed ? "PASS" : "FAIL",
                        g.value, g.relation, g.limit, g.unit);
  }
  j["gates"] = ga;
  j["passed"] = calib::all_passed(gates);
  if (o.json) {
    fmt::print("{}\n", j.dump(2));
  } else {
    std::fputs(text.c_str(), stdout);
  }
  return calib::all_passed(gates) ? exit_ok : exit_refused;
}

int run_import(const Options& o) {
  calib::Calibration c = start_calibration(o, "import");
  calib::MatlabScales s{o.csv.accel_fs_code, o.csv.gyro_fs_code, o.csv.mag_output_bits};
  std::string hashes;
  auto open = [](const std::string& p) {
    std::ifstream f(p);
    if (!f) throw std::runtime_error("cannot open " + p);
    return f;
  };
  if (!o.acel_txt.empty()) {
    auto f = open(o.acel_txt);
    c.accel = calib::import_calib_acel(f, s);
  }
  if (!o.giro_txt.empty()) {
    auto f = open(o.giro_txt);
    c.gyro = calib::import_calib_giro(f, s);
  }
  if (!o.mag_txt.empty()) {
    auto f = open(o.mag_txt);
    c.mag = calib::import_calib_mag(f, s, o.expected_field_uT > 0.0 ? std::optional<double>(o.expected_field_uT)
                                                                    : std::nullopt);
  }
  std::string paths;
  for (const auto* p : {&o.acel_txt, &o.giro_txt, &o.mag_txt}) {
    if (p->empty()) continue;
    paths += (paths.empty() ? "" : ";") + *p;
    hashes += (hashes.empty() ? "" : ";") + parse::sha256_hex(parse::read_file_bytes(*p));
  }
  if (paths.empty()) throw std::invalid_argument("import: give --acel, --giro and/or --mag");
  c.provenance.input_path = paths;
  c.provenance.input_sha256 = hashes;
  print(o, "bbx-calib import\n" + format_calibration(c));
  return write_output(o, c, true);
}

int run_export(const Options& o) {
  std::ifstream f(o.calib_file);
  if (!f) throw std::runtime_error("cannot open calibration " + o.calib_file);
  const calib::Calibration c = calib::read_calibration(f);
  const calib::MatlabScales s{o.csv.accel_fs_code, o.csv.gyro_fs_code, o.csv.mag_output_bits};
  const std::filesystem::path dir(o.out_dir.empty() ? "." : o.out_dir);
  auto put = [&](const char* name, const std::string& text) {
    std::ofstream of(dir / name, std::ios::binary);
    of << text;
    if (!of) throw std::runtime_error("cannot write " + (dir / name).string());
    fmt::print("wrote {}\n", (dir / name).string());
  };
  if (c.accel.calibrated) put("calib_acel.txt", calib::export_calib_acel(c.accel, s));
  if (c.gyro.calibrated) put("calib_giro.txt", calib::export_calib_giro(c.gyro, s));
  if (c.mag.calibrated) put("calib_mag.txt", calib::export_calib_mag(c.mag, s));
  return exit_ok;
}

void add_input_options(CLI::App* sc, Options& o, bool needs_output) {
  sc->add_option("input", o.input, "dump file, or CSV with ax_raw.. or ax_mps2.. columns")->required();
  sc->add_option("--accel-fs", o.csv.accel_fs_code, "ACCEL_FS_SEL code of raw CSV columns (0..3 = +-2..16 g)")
      ->check(CLI::Range(0, 3))->capture_default_str();
  sc->add_option("--gyro-fs", o.csv.gyro_fs_code, "GYRO_FS_SEL code of raw CSV columns (0..3 = +-250..2000 dps)")
      ->check(CLI::Range(0, 3))->capture_default_str();
  sc->add_flag("--json", o.json, "print JSON instead of the readable summary");
  if (needs_output) {
    sc->add_option("-o,--output", o.output, "calibration file to write (calib.json)");
    sc->add_option("--base", o.base, "start from this calibration file (other sensors kept)");
    sc->add_flag("--force", o.force, "write even if a quality gate fails (recorded in the file)");
    sc->add_option("--date", o.date, "creation time to record (ISO 8601; default: now, UTC)");
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bbx-calib: self-tests and calibration for the bbx black box (thesis 2.1.4, 2.2, 4.1, 4.2)"};
  app.set_version_flag("--version", std::string(bbx::version_string) + " (" + bbx::git_hash + ")");
  app.require_subcommand(1);
  Options o;

  auto* factory = app.add_subcommand("factory", "self-tests, six-point, min/max and drift check from a dump's #[f f]# / #[l l]#");
  add_input_options(factory, o, true);
  auto* selftest = app.add_subcommand("selftest", "IMU and AK8963 self-test verdicts (and drift) from a dump");
  add_input_options(selftest, o, false);
  auto* gyro = app.add_subcommand("gyro", "gyro bias from a static capture (eq. 2.10)");
  add_input_options(gyro, o, true);
  gyro->add_option("--method", o.gyro_method, "mean | static-intervals")->capture_default_str();
  auto* accel = app.add_subcommand("accel", "accelerometer calibration from static poses");
  add_input_options(accel, o, true);
  accel->add_option("--method", o.accel_method, "six-point | lsq (auto model) | axis | misalignment")
      ->capture_default_str();
  accel->add_option("--gravity-mps2", o.gravity_mps2, "magnitude to fit |a| to")->capture_default_str();
  auto* mag = app.add_subcommand("mag", "magnetometer hard/soft-iron calibration");
  add_input_options(mag, o, true);
  mag->add_option("--method", o.mag_method, "minmax | lq | eye | diag | sym | auto | 2d")->capture_default_str();
  for (auto* sc : {mag, factory}) {
    sc->add_option("--field-uT", o.expected_field_uT, "expected local field (plausibility within x1.5)");
  }
  auto* apply = app.add_subcommand("apply", "write a calibrated CSV from an input and a calibration file");
  add_input_options(apply, o, false);
  apply->add_option("-c,--calib", o.calib_file, "calibration file")->required();
  apply->add_option("-o,--output", o.output, "CSV to write (default stdout)");
  auto* check = app.add_subcommand("check", "evaluate a calibration on new data");
  add_input_options(check, o, false);
  check->add_option("-c,--calib", o.calib_file, "calibration file")->required();
  check->add_option("--gravity-mps2", o.gravity_mps2, "magnitude |a| should have")->capture_default_str();
  auto* imp = app.add_subcommand("import", "read the thesis's MATLAB calib_acel/giro/mag.txt into a calibration file");
  imp->add_option("--acel", o.acel_txt, "calib_acel.txt");
  imp->add_option("--giro", o.giro_txt, "calib_giro.txt");
  imp->add_option("--mag", o.mag_txt, "calib_mag.txt");
  imp->add_option("--accel-fs", o.csv.accel_fs_code, "ACCEL_FS_SEL of the MATLAB capture")->capture_default_str();
  imp->add_option("--gyro-fs", o.csv.gyro_fs_code, "GYRO_FS_SEL of the MATLAB capture")->capture_default_str();
  imp->add_option("--field-uT", o.expected_field_uT, "field strength to record (not in calib_mag.txt)");
  imp->add_option("-o,--output", o.output, "calibration file to write");
  imp->add_option("--date", o.date, "creation time to record");
  imp->add_flag("--json", o.json, "print the JSON");
  auto* exp = app.add_subcommand("export", "write calib_acel/giro/mag.txt (thesis MATLAB format)");
  exp->add_option("-c,--calib", o.calib_file, "calibration file")->required();
  exp->add_option("--dir", o.out_dir, "directory to write into (default .)");
  exp->add_option("--accel-fs", o.csv.accel_fs_code, "ACCEL_FS_SEL to express counts in")->capture_default_str();
  exp->add_option("--gyro-fs", o.csv.gyro_fs_code, "GYRO_FS_SEL to express counts in")->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? exit_ok : exit_usage;
  }
  try {
    if (*factory) return run_factory(o);
    if (*selftest) return run_selftest(o);
    if (*gyro) return run_gyro(o);
    if (*accel) return run_accel(o);
    if (*mag) return run_mag(o);
    if (*apply) return run_apply(o);
    if (*check) return run_check(o);
    if (*imp) return run_import(o);
    if (*exp) return run_export(o);
  } catch (const calib::CalibrationFileError& e) {
    std::fprintf(stderr, "bbx-calib: calibration file: %s\n", e.what());
    return exit_usage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bbx-calib: %s\n", e.what());
    return exit_usage;
  }
  return exit_usage;
}
