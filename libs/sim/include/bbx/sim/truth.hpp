#pragma once
// Ground truth of a simulation at one instant (docs/conventions.md: NED, Hamilton w,x,y,z).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace bbx::sim {

struct TruthState {
  double t_s = 0.0;  ///< scenario clock
  /// Attitude of the MPU: ned_from_mpu (sensor-to-NED), v_ned = q v_mpu q*.
  Eigen::Quaterniond ned_from_mpu = Eigen::Quaterniond::Identity();
  /// Attitude of the vehicle body: ned_from_body.
  Eigen::Quaterniond ned_from_body = Eigen::Quaterniond::Identity();
  Eigen::Vector3d gyro_in_mpu_rads = Eigen::Vector3d::Zero();   ///< true angular velocity, MPU frame
  Eigen::Vector3d accel_in_mpu_mps2 = Eigen::Vector3d::Zero();  ///< true specific force R^T(a - g)
  Eigen::Vector3d mag_in_mag_uT = Eigen::Vector3d::Zero();      ///< Earth field in the AK8963 frame
  Eigen::Vector3d position_ned_m = Eigen::Vector3d::Zero();     ///< from the scenario origin
  Eigen::Vector3d velocity_ned_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_ned_mps2 = Eigen::Vector3d::Zero();     ///< kinematic acceleration a
  double speed_mps = 0.0;
  /// ZYX Euler angles of ned_from_body (heading clockwise from north), degrees.
  double heading_deg = 0.0;
  double pitch_deg = 0.0;
  double roll_deg = 0.0;
  std::size_t segment = 0;  ///< index of the active segment
  /// Crash delta-V accumulated by the current/last crash pulse, in the body frame at its start
  /// (zero before the first crash).
  Eigen::Vector3d crash_delta_v_body_mps = Eigen::Vector3d::Zero();
};

/// Truth of one crash pulse.
struct CrashTruth {
  std::size_t segment = 0;
  double t0_s = 0.0;          ///< time zero: pulse start
  double duration_s = 0.0;
  double peak_mps2 = 0.0;     ///< peak kinematic acceleration of the pulse
  double delta_v_mps = 0.0;   ///< |delta-V| of the pulse
  Eigen::Vector3d direction_ned = Eigen::Vector3d::Zero();  ///< unit acceleration direction
  Eigen::Vector3d delta_v_body_mps = Eigen::Vector3d::Zero();  ///< total, body frame at t0
  double pdof_deg = 0.0;
  std::string shape;
};

}  // namespace bbx::sim
