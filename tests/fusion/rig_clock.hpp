#pragma once
// Ties a rig dump's samples to scenario time: bbx-rig's mpu_log.csv (testdata/rig/README.md)
// lists every latched MPU-9250 sample with its scenario time and raw registers.
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <bbx/imu/sample.hpp>

namespace bbx_test {

// Scenario time of the first mpu_log latch whose accel+gyro raw values equal the sample's.
inline std::optional<double> scenario_time_of(const std::string& log_path, const bbx::imu::ImuSample& s) {
  std::ifstream in(log_path);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::string f;
    std::vector<double> v;
    while (std::getline(fields, f, ',')) v.push_back(std::stod(f));
    if (v.size() < 8) continue;
    const auto same = [&](std::size_t col, double raw) { return v[col] == raw; };
    if (same(1, s.accel_raw.xyz[0]) && same(2, s.accel_raw.xyz[1]) && same(3, s.accel_raw.xyz[2]) &&
        same(5, s.gyro_raw.xyz[0]) && same(6, s.gyro_raw.xyz[1]) && same(7, s.gyro_raw.xyz[2]))
      return v[0];
  }
  return std::nullopt;
}

}  // namespace bbx_test
