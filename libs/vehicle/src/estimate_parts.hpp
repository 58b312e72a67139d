#pragma once
// Internal steps of estimate_mounting (mounting.cpp): down from rest, forward from GPS.
#include <optional>
#include <span>

#include <Eigen/Core>

#include <bbx/vehicle/mounting.hpp>

namespace bbx::vehicle::detail {

struct DownEstimate {
  Eigen::Vector3d down_mpu = Eigen::Vector3d::Zero();  ///< unit vector, MPU frame
  double sigma_deg = 0.0;                              ///< statistical 1-sigma (scatter / sqrt n)
};

/// GPS speed at the fix time interpolated linearly between valid fixes (m/s), or nullopt when no
/// valid fix lies within max_gap_s.
class GpsSpeed {
 public:
  GpsSpeed(std::span<const parse::GpsRecord> gps, const MountingParams& p);
  [[nodiscard]] std::optional<double> at(double t_s) const;
  struct Fix {
    double t_s;
    double speed_mps;
  };
  [[nodiscard]] const std::vector<Fix>& fixes() const { return fixes_; }

 private:
  std::vector<Fix> fixes_;
  double max_gap_s_;
};

[[nodiscard]] std::optional<DownEstimate> estimate_down(std::span<const imu::ImuSample> s,
                                                        const GpsSpeed& speed,
                                                        const MountingParams& p,
                                                        MountingEvidence& ev);

struct ForwardEstimate {
  Eigen::Vector3d forward_mpu = Eigen::Vector3d::Zero();  ///< unit, perpendicular to down
  double sigma_deg = 0.0;
};

[[nodiscard]] std::optional<ForwardEstimate> estimate_forward(std::span<const imu::ImuSample> s,
                                                              const GpsSpeed& speed,
                                                              const Eigen::Vector3d& down_mpu,
                                                              const MountingParams& p,
                                                              MountingEvidence& ev);

}  // namespace bbx::vehicle::detail
