#pragma once
// Mahony's explicit complementary filter (Mahony, Hamel, Pflimlin 2008, "Nonlinear
// complementary filters on the special orthogonal group", IEEE TAC 53(5); Mahony2008 (32) in quaternion
// form) with the gravity and magnetic-field directions as the two vectorial measurements, in
// double precision. The earth-frame field reference has its horizontal part on north, taken from
// the current estimate (as Madgwick2010 (45)-(46)), so magnetic inclination need not be known.
//
//   w_mes = k_a a x a_hat + k_m m x m_hat        (a, m measured unit vectors; hats = R^T ref)
//   q_dot = 1/2 q (x) (w_gyro - b + kp w_mes),   b_dot = -ki w_mes
//
// Params / Coeffs / State as Madgwick (madgwick.hpp); the quaternion is nwu_from_f.
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace bbx::fusion {

struct MahonyParams {
  /// Proportional gain k_P [rad/s], (0, 100]: higher follows accel/mag faster (more noise and
  /// more tilt from linear acceleration), lower trusts the gyro longer.
  double kp = 1.0;
  /// Integral gain k_I [rad/s^2], [0, 100]: the gyro-bias estimate's gain; 0 disables it.
  double ki = 0.0;
  /// Weight of the magnetometer term relative to the accelerometer's [-], [0, 10].
  double mag_weight = 1.0;

  [[nodiscard]] std::vector<std::string> validate() const;
};

struct MahonyCoeffs {
  double sample_period_s = 0.01;
  MahonyParams p;
};

struct MahonyState {
  Eigen::Quaterniond nwu_from_f = Eigen::Quaterniond::Identity();
  Eigen::Vector3d gyro_bias_rads = Eigen::Vector3d::Zero();
};

class Mahony {
 public:
  /// Throws std::invalid_argument listing every reason if params or sample period are unusable.
  explicit Mahony(const MahonyParams& params, double sample_period_s,
                  const MahonyState& initial = {});

  /// One step; accel and mag in any unit (normalised), frame F. A zero accel skips the step
  /// (returns false); a zero mag (or use_mag false) uses the accelerometer alone.
  bool update(const Eigen::Vector3d& gyro_rads, const Eigen::Vector3d& accel,
              const Eigen::Vector3d& mag, bool use_mag);

  [[nodiscard]] const MahonyState& state() const { return state_; }

 private:
  MahonyCoeffs coeffs_;
  MahonyState state_;
};

}  // namespace bbx::fusion
