#pragma once
// The bench's generated dump: >= 100 MB of m records (1,900,000 slots, a wrapped ring, fixed
// seed), written with DumpWriter. Shared by bbx_parse_bench, bbx_parse_make_input and
// tests/parse/owned_input_test.cpp (a smaller one).
#include <bbx/parse/dump.hpp>
#include <bbx/parse/dump_writer.hpp>

#include <cstdint>
#include <random>
#include <string>

namespace bbx::parse::bench {

/// A wrapped ring of `slots` m records (~63 bytes per line), fixed seed.
inline std::string generated_dump(std::uint32_t slots) {
  std::string out;
  out.reserve(std::size_t{64} * slots + 4096);
  bbx::parse::DumpWriter w(out);
  w.version_line();
  w.begin(bbx::parse::SectionId::m);
  const std::pair<const char*, std::int64_t> header[] = {
      {"sample_period_us", 10000}, {"smplrt_div", 9}, {"gyro_dlpf_cfg", 6},
      {"accel_dlpf_cfg", 6}, {"accel_fs_code", 2}, {"gyro_fs_code", 3}, {"mag_bits", 16},
      {"mag_mode", 6}, {"asa_x", 179}, {"asa_y", 180}, {"asa_z", 167}, {"record_bytes", 18},
      {"ring_start_address", 0}, {"ring_end_address", 18LL * slots},
      {"first_address", 18LL * 1000}, {"last_address", 18LL * 999},
      {"trigger_address", 18LL * (slots > 1'000'000 ? 500'000 : slots / 2)}};
  for (const auto& [name, value] : header) w.field(name, value);
  std::mt19937 rng(7);
  std::normal_distribution<double> accel(0.0, 3000.0);
  std::normal_distribution<double> gyro(0.0, 300.0);
  std::normal_distribution<double> mag(0.0, 400.0);
  const auto clamp16 = [](double v) {
    return static_cast<std::int16_t>(v < -32768 ? -32768 : v > 32767 ? 32767 : v);
  };
  for (std::uint32_t s = 0; s < slots; ++s) {
    w.imu_record(s, 18 * s,
                 {clamp16(accel(rng)), clamp16(accel(rng)), clamp16(4096 + accel(rng)),
                  clamp16(gyro(rng)), clamp16(gyro(rng)), clamp16(gyro(rng)),
                  clamp16(mag(rng)), clamp16(mag(rng)), clamp16(mag(rng))});
  }
  w.end();
  w.end_marker();
  return out;
}

inline const std::string& big_dump() {
  static const std::string dump = generated_dump(1'900'000);  // ~63 bytes per line: > 100 MiB
  return dump;
}

}  // namespace bbx::parse::bench
