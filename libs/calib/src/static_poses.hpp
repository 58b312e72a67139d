#pragma once
// Shared by the command procedures: means of the static intervals of a capture, and helpers.
#include <string>
#include <vector>

#include <Eigen/Core>

#include <bbx/calib/command.hpp>
#include <bbx/calib/fit_report.hpp>
#include <bbx/calib/mag_fit.hpp>
#include <bbx/calib/static_detector.hpp>

namespace bbx::calib {

inline std::vector<Eigen::Vector3d> static_pose_means(const SampleInput& in) {
  const auto g = gyro_of(in);
  const auto a = accel_of(in);
  const auto det = in.table.has_gyro ? detect_static_intervals(g, a) : detect_static_intervals(a, a);
  std::vector<Eigen::Vector3d> out;
  for (const auto& iv : det.intervals) out.push_back(iv.accel_mean_mps2);
  return out;
}

[[nodiscard]] std::string failed_gate_names(const FitReport& r);
[[nodiscard]] MagFitParams mag_fit_params(const FitCommandParams& p);

}  // namespace bbx::calib
