#include "inputs.hpp"

#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include <bbx/parse/sha256.hpp>

namespace bbx::calib_app {

Input load_input(const std::string& path, const calib::CsvInputParams& csv) {
  Input in;
  in.path = path;
  std::string bytes;
  try {
    bytes = parse::read_file_bytes(path);
  } catch (const parse::ReadError& e) {
    throw std::runtime_error(e.what());
  }
  in.sha256 = parse::sha256_hex(bytes);
  parse::ParseOptions opt;
  opt.source_name = path;
  parse::ParseResult r = parse::parse_dump(bytes, opt);
  if (r.is_dump) {
    in.is_dump = true;
    in.table.samples = r.imu.samples;
    in.table.has_accel = in.table.has_gyro = in.table.has_mag = !r.imu.samples.empty();
    in.dump = std::move(r);
    return in;
  }
  std::istringstream ss(bytes);
  try {
    in.table = calib::read_sample_csv(ss, csv);
  } catch (const calib::CsvError& e) {
    throw std::runtime_error(fmt::format("{}: not a dump, and as CSV: {}", path, e.what()));
  }
  return in;
}

namespace {
template <typename F>
std::vector<Eigen::Vector3d> pick(const Input& in, std::uint32_t bad, F f) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(in.table.samples.size());
  for (const auto& s : in.table.samples) {
    if ((s.flags & bad) == 0) out.push_back(f(s));
  }
  return out;
}
}  // namespace

std::vector<Eigen::Vector3d> accel_of(const Input& in) {
  return pick(in, imu::flag_accel_saturated | imu::flag_gyro_saturated,
              [](const imu::ImuSample& s) { return s.accel_mps2; });
}
std::vector<Eigen::Vector3d> gyro_of(const Input& in) {
  return pick(in, imu::flag_accel_saturated | imu::flag_gyro_saturated,
              [](const imu::ImuSample& s) { return s.gyro_rads; });
}
std::vector<Eigen::Vector3d> mag_of(const Input& in) {
  return pick(in, imu::flag_mag_overflow | imu::flag_mag_not_ready,
              [](const imu::ImuSample& s) { return s.mag_uT; });
}

}  // namespace bbx::calib_app
