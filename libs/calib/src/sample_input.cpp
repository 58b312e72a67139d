#include <bbx/calib/sample_input.hpp>

#include <sstream>

#include <fmt/format.h>

#include <bbx/calib/sample_limits.hpp>

namespace bbx::calib {

SampleInput load_samples(const io::Input& in, const CsvInputParams& csv) {
  SampleInput s;
  s.path = in.name;
  s.sha256 = in.sha256;
  if (in.kind == io::FileKind::dump) {
    parse::ParseOptions opt;
    opt.source_name = in.name;
    opt.input_sha256 = in.sha256;  // hashed once, on read
    parse::ParseResult r = parse::parse_dump(in.bytes, opt);
    if (!r.is_dump) throw io::Failure(io::ExitCode::invalid, in.name + ": not a bbx dump");
    s.is_dump = true;
    s.table.samples = r.imu.samples;
    s.table.has_accel = s.table.has_gyro = s.table.has_mag = !r.imu.samples.empty();
    s.dump = std::move(r);
    return s;
  }
  if (in.kind != io::FileKind::imu_csv)
    throw io::Failure(io::ExitCode::invalid,
                      fmt::format("{}: is {}, expected a dump or a sample CSV", in.name,
                                  io::to_string(in.kind)));
  std::istringstream ss(in.bytes);
  try {
    s.table = read_sample_csv(ss, csv);
  } catch (const CsvError& e) {
    throw io::Failure(io::ExitCode::invalid, fmt::format("{}: {}", in.name, e.what()));
  }
  // SI values from a file are not bounded by any raw range: an absurd one is refused with its line.
  for (const auto& sample : s.table.samples) {
    if (const auto why = impossible_sample(sample, s.table.has_mag))
      throw io::Failure(io::ExitCode::invalid, fmt::format("{}: {} line {}", in.name, *why, sample.line));
  }
  return s;
}

SampleInput load_dump(const io::Input& in) {
  if (in.kind != io::FileKind::dump)
    throw io::Failure(io::ExitCode::invalid, in.name + ": not a black-box dump");
  return load_samples(in, {});
}

namespace {
template <typename F>
std::vector<Eigen::Vector3d> pick(const SampleInput& in, std::uint32_t bad, F f) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(in.table.samples.size());
  for (const auto& s : in.table.samples) {
    if ((s.flags & bad) == 0) out.push_back(f(s));
  }
  return out;
}
}  // namespace

std::vector<Eigen::Vector3d> accel_of(const SampleInput& in) {
  return pick(in, imu::flag_accel_saturated | imu::flag_gyro_saturated,
              [](const imu::ImuSample& s) { return s.accel_mps2; });
}
std::vector<Eigen::Vector3d> gyro_of(const SampleInput& in) {
  return pick(in, imu::flag_accel_saturated | imu::flag_gyro_saturated,
              [](const imu::ImuSample& s) { return s.gyro_rads; });
}
std::vector<Eigen::Vector3d> mag_of(const SampleInput& in) {
  return pick(in, imu::flag_mag_overflow | imu::flag_mag_not_ready,
              [](const imu::ImuSample& s) { return s.mag_uT; });
}

}  // namespace bbx::calib
