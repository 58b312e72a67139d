#pragma once
// Internal to libs/sim: what every motion segment model of the trajectory (trajectory.cpp) shares,
// the body's kinematic state and the model interface.
#include <Eigen/Core>

#include <bbx/imu/units.hpp>

namespace bbx::sim::detail {

using Eigen::Matrix3d;
using Eigen::Vector3d;
inline constexpr double kDeg = bbx::imu::rad_per_deg;

/// Kinematic state of the vehicle body.
struct Kin {
  Matrix3d ned_from_body = Matrix3d::Identity();
  Vector3d w_body_rads = Vector3d::Zero();
  Vector3d p_ned_m = Vector3d::Zero();
  Vector3d v_ned_mps = Vector3d::Zero();
  Vector3d a_ned_mps2 = Vector3d::Zero();
  Vector3d crash_dv_body_mps = Vector3d::Zero();
};

class Model {
 public:
  explicit Model(double duration_s) : duration_s_(duration_s) {}
  virtual ~Model() = default;
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;
  [[nodiscard]] virtual Kin at(double tau) const = 0;
  [[nodiscard]] double duration_s() const { return duration_s_; }

 private:
  double duration_s_;
};

/// Rest kinematics (position held, zero velocity) with a given attitude and rate.
inline Kin at_rest(const Kin& start, const Matrix3d& r, const Vector3d& w) {
  Kin k = start;
  k.ned_from_body = r;
  k.w_body_rads = w;
  k.v_ned_mps.setZero();
  k.a_ned_mps2.setZero();
  return k;
}

}  // namespace bbx::sim::detail
