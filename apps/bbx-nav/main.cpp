// bbx-nav: GPS-aided inertial navigation of a dump (docs/bbx-nav.md). Thin front end: options ->
// NavParams, parse (bbx::parse), calibrate (bbx::calib), mounting (bbx::vehicle), one
// bbx::nav::navigate call, nav.csv + sidecar JSON written to temp files and renamed.
// Exit codes: 0 ok, 1 input unreadable, 2 usage, 3 not a dump / no samples, 4 calibration or
// mounting unusable, 5 output not written, 6 navigation failed.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <bbx/calib/calibration_file.hpp>
#include <bbx/calib/imu_model.hpp>
#include <bbx/nav/nav_output.hpp>
#include <bbx/nav/navigate.hpp>
#include <bbx/parse/dump.hpp>
#include <bbx/parse/sha256.hpp>
#include <bbx/vehicle/mounting.hpp>
#include <bbx/version.hpp>

namespace {

// Writes via a temporary file in the same directory and renames it over `path` (all or nothing).
template <class Writer>
bool write_atomically(const std::string& path, Writer&& write) {
  const std::string tmp = path + ".tmp-bbx-nav";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return false;
    write(out);
    out.flush();
    if (!out) { std::error_code ec; std::filesystem::remove(tmp, ec); return false; }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) std::filesystem::remove(tmp, ec);
  return !ec;
}

std::optional<double> recorded_gravity(const bbx::parse::ParseResult& r) {
  const auto text = r.factory.text("gravity_local_text");
  if (!text) return std::nullopt;
  try {
    const double g = std::stod(*text);
    if (g > 9.7 && g < 9.9) return g;
  } catch (const std::exception&) {}
  return std::nullopt;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bbx-nav: GPS-aided inertial navigation (error-state Kalman filter + RTS smoother)"};
  std::string dump_path, calib_path, mounting = "estimate", out_path, meta_path;
  bbx::nav::NavParams p;
  bool no_mag = false;
  app.add_option("dump", dump_path, "black-box dump")->required();
  app.add_option("--calib", calib_path, "bbx-calib calibration JSON");
  app.add_option("--mounting", mounting, "estimate | identity | seed | FILE (docs/vehicle.md)");
  app.add_option("-o,--output", out_path, "nav.csv")->required();
  app.add_option("--meta", meta_path, "sidecar JSON (default: output with .json)");
  app.add_option("--declination", p.declination_deg, "declination override, deg east (default IGRF-13)");
  app.add_option("--gravity", p.gravity_mps2, "local gravity override, m/s^2");
  app.add_option("--gps-latency", p.gps_latency_s, "GPS epoch to record delay, s");
  app.add_flag("--no-mag", no_mag, "do not use the magnetometer heading");
  CLI11_PARSE(app, argc, argv);
  p.use_magnetometer = !no_mag;
  if (const auto e = p.validate(); !e.empty()) { fmt::print(stderr, "bbx-nav: {}\n", e.front()); return 2; }
  if (meta_path.empty()) meta_path = std::filesystem::path(out_path).replace_extension(".json").string();

  bbx::parse::ParseResult dump;
  try { dump = bbx::parse::parse_dump_file(dump_path); }
  catch (const bbx::parse::ReadError& e) { fmt::print(stderr, "bbx-nav: {}\n", e.what()); return 1; }
  if (!dump.is_dump || dump.imu.samples.size() < 2) {
    fmt::print(stderr, "bbx-nav: {}: not a dump or fewer than 2 IMU samples\n", dump_path);
    return 3;
  }
  nlohmann::json meta{{"tool", "bbx-nav"}, {"bbx_version", bbx::version_string}, {"git_hash", bbx::git_hash},
                      {"input", {{"path", dump_path}, {"sha256", dump.input_sha256}, {"parse_errors", dump.error_count()}}}};
  bbx::calib::Calibration calib;
  if (!calib_path.empty()) {
    try {
      std::ifstream in(calib_path, std::ios::binary);
      if (!in) throw std::runtime_error("cannot read the file");
      calib = bbx::calib::read_calibration(in);
    } catch (const std::exception& e) { fmt::print(stderr, "bbx-nav: {}: {}\n", calib_path, e.what()); return 4; }
    meta["calibration"] = {{"path", calib_path}, {"sha256", bbx::parse::sha256_hex(bbx::parse::read_file_bytes(calib_path))}};
  } else {
    fmt::print(stderr, "bbx-nav: warning: no --calib: raw datasheet-scale sensors (biases and iron not removed)\n");
    meta["calibration"] = nullptr;
  }
  const auto samples = bbx::calib::apply_calibration(calib, dump.imu.samples);

  bbx::vehicle::Mounting m;
  if (mounting == "estimate") m = bbx::vehicle::estimate_mounting(samples, dump.gps.records);
  else if (mounting == "identity") m = bbx::vehicle::identity_mounting();
  else if (mounting == "seed") m = bbx::vehicle::seed_mounting();
  else {
    try { m = bbx::vehicle::mounting_from_json(bbx::parse::read_file_bytes(mounting)); }
    catch (const std::exception& e) { fmt::print(stderr, "bbx-nav: {}\n", e.what()); return 1; }
  }
  if (!m.valid) {
    fmt::print(stderr, "bbx-nav: mounting '{}' unusable: {} (give --mounting)\n", mounting,
               m.problems.empty() ? "no reason given" : m.problems.front());
    return 4;
  }
  meta["mounting"] = {{"method", bbx::vehicle::to_string(m.method)}, {"uncertainty_deg", m.uncertainty_deg},
                      {"body_from_mpu", {{m.body_from_mpu(0, 0), m.body_from_mpu(0, 1), m.body_from_mpu(0, 2)},
                                         {m.body_from_mpu(1, 0), m.body_from_mpu(1, 1), m.body_from_mpu(1, 2)},
                                         {m.body_from_mpu(2, 0), m.body_from_mpu(2, 1), m.body_from_mpu(2, 2)}}},
                      {"problems", m.problems}};

  const auto gps = bbx::nav::gps_fixes(dump.gps.records);
  bbx::nav::NavResult r;
  try {
    r = bbx::nav::navigate({samples, gps.fixes, m.body_from_mpu, recorded_gravity(dump)}, p);
  } catch (const std::exception& e) { fmt::print(stderr, "bbx-nav: {}\n", e.what()); return 6; }
  meta["parameters"] = bbx::nav::params_json(p);
  meta["result"] = bbx::nav::summary_json(r, m.body_from_mpu);
  meta["result"]["gps_records_untimed"] = gps.untimed;

  if (!write_atomically(out_path, [&](std::ostream& o) { bbx::nav::write_nav_csv(o, r); }) ||
      !write_atomically(meta_path, [&](std::ostream& o) { o << meta.dump(2) << "\n"; })) {
    fmt::print(stderr, "bbx-nav: cannot write '{}' / '{}'\n", out_path, meta_path);
    return 5;
  }
  for (const auto& w : r.warnings) fmt::print(stderr, "bbx-nav: warning: {}\n", w);
  const auto& last = r.smoothed.back();
  fmt::print("bbx-nav: {} samples, mounting {} ({:.2f} deg), declination {:.2f} deg ({}), final speed {:.2f} km/h\n",
             r.smoothed.size(), bbx::vehicle::to_string(m.method), m.uncertainty_deg, r.declination_deg,
             r.declination_source, last.velocity_ned_mps.norm() * 3.6);
  return 0;
}
