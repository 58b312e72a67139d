#pragma once
// Ties a rig dump's samples to scenario time: bbx-rig's mpu_log.csv (testdata/rig/README.md)
// lists every latched MPU-9250 sample with its scenario time and raw registers. The one copy for
// every test that scores a rig dump against its scenario's truth.
#include <array>
#include <cstdio>
#include <fstream>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <bbx/imu/sample.hpp>

namespace bbx_test {

/// Offset from the dump's t_s axis to scenario time (scenario_t = t_s + offset): found where
/// `run` consecutive samples from samples[at] equal consecutive latches in raw accel and gyro (one
/// sample alone is ambiguous at rest). nullopt if the dump is not in the log.
inline std::optional<double> rig_clock_offset(const std::string& mpu_log_path,
                                              std::span<const bbx::imu::ImuSample> samples,
                                              std::size_t at = 0, std::size_t run = 4) {
  if (at + run > samples.size()) return std::nullopt;
  std::ifstream in(mpu_log_path);
  std::string line;
  std::getline(in, line);  // header: t_s, ax, ay, az, temp, gx, gy, gz, ...
  std::vector<std::pair<double, std::array<int, 6>>> log;
  while (std::getline(in, line)) {
    double t = 0.0;
    std::array<int, 7> v{};
    if (std::sscanf(line.c_str(), "%lf,%d,%d,%d,%d,%d,%d,%d", &t, &v[0], &v[1], &v[2], &v[3], &v[4], &v[5],
                    &v[6]) != 8)
      continue;
    log.push_back({t, {v[0], v[1], v[2], v[4], v[5], v[6]}});
  }
  const auto same = [&](std::size_t j, std::size_t i) {
    for (std::size_t a = 0; a < 3; ++a)
      if (log[j].second[a] != samples[i].accel_raw.xyz[a] || log[j].second[3 + a] != samples[i].gyro_raw.xyz[a])
        return false;
    return true;
  };
  for (std::size_t j = 0; j + run <= log.size(); ++j) {
    std::size_t r = 0;
    while (r < run && same(j + r, at + r)) ++r;
    if (r == run) return log[j].first - samples[at].t_s;
  }
  return std::nullopt;
}

}  // namespace bbx_test
