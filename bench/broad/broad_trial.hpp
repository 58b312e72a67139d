#pragma once
// One BROAD trial (Laidig et al. 2021, doi:10.3390/data6070072; files: ../shared/broad/README.md)
// read from its MATLAB v5 file with libmatio.
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace bbx::bench {

struct BroadTrial {
  std::string name;  ///< file stem, e.g. "01_undisturbed_slow_rotation_A"
  double sampling_rate_hz = 0.0;
  std::vector<Eigen::Vector3d> gyro_rads, accel_mps2, mag_uT;  ///< sensor frame
  std::vector<Eigen::Quaterniond> enu_from_sensor;  ///< optical truth; NaN where tracking was lost
  std::vector<bool> movement;                       ///< scored samples
};

/// Throws std::runtime_error naming the file and the variable on any read or shape problem.
[[nodiscard]] BroadTrial read_broad_trial(const std::filesystem::path& mat_file);

/// The trials (*.mat) in dir, sorted by name; empty if the directory does not exist.
[[nodiscard]] std::vector<std::filesystem::path> list_broad_trials(const std::filesystem::path& dir);

}  // namespace bbx::bench
