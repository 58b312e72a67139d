#pragma once
// Madgwick's gradient-descent orientation filter, IMU (accel + gyro) and MARG (accel + gyro +
// magnetometer) variants, exactly as the x-io MATLAB class MadgwickAHRS used by the thesis
// (Appendix A; Madgwick 2010, "An efficient orientation filter for inertial and
// inertial/magnetic sensor arrays"; cited as Madgwick2010 (N): equations 12, 25, 26, 29, 30, 33,
// 34 and 42 to 46), in double precision.
// Deliberately NOT reproduced from the widely copied C version: the magnetometer reference
// terms missing their factor 2, and the type-punned fast inverse square root.
//
// Split as Params (tuning, rate independent) / Coeffs (derived once from Params and the sample
// period) / State (the quaternion, readable and restorable so a log can be processed in chunks).
// The quaternion is nwu_from_f (docs/conventions.md "Quaternions"): v_nwu = q v_f q*.
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace bbx::fusion {

struct MadgwickParams {
  /// Gain of the gradient-descent correction [rad/s], the MATLAB class's `Beta` (thesis: 0.1).
  /// Higher: faster convergence to accel/mag, more noise and more disturbance by linear
  /// acceleration; lower: smoother, slower, more gyro drift. Range (0, 10].
  double beta = 0.1;

  [[nodiscard]] std::vector<std::string> validate() const;
};

struct MadgwickCoeffs {
  double sample_period_s = 0.01;  ///< integration step, the MATLAB class's `SamplePeriod`
  double beta = 0.1;
};

/// Throws std::invalid_argument listing the reasons if params or sample period are unusable
/// (sample period must be finite and in (0, 10] s).
[[nodiscard]] MadgwickCoeffs make_madgwick_coeffs(const MadgwickParams& params,
                                                  double sample_period_s);

struct MadgwickState {
  /// nwu_from_f; the MATLAB class's default `Quaternion = [1 0 0 0]`.
  Eigen::Quaterniond nwu_from_f = Eigen::Quaterniond::Identity();
  friend bool operator==(const MadgwickState& a, const MadgwickState& b) {
    return a.nwu_from_f.coeffs() == b.nwu_from_f.coeffs();
  }
};

enum class UpdateOutcome {
  updated,
  skipped_zero_accel,  ///< |accel| == 0: state unchanged (MATLAB: `return`)
  skipped_zero_mag,    ///< MARG with |mag| == 0: state unchanged (MATLAB: `return`)
};

class Madgwick {
 public:
  explicit Madgwick(const MadgwickParams& params, double sample_period_s,
                    const MadgwickState& initial = {});

  /// One IMU step (MATLAB `UpdateIMU`). gyro in rad/s, accel in any unit (it is normalised),
  /// both in frame F. If the correction's gradient is exactly zero (measurement already
  /// matches), only the gyro is integrated (MATLAB would produce NaN from 0/0 there).
  UpdateOutcome update_imu(const Eigen::Vector3d& gyro_rads, const Eigen::Vector3d& accel);
  /// One MARG step (MATLAB `Update`); mag in any unit (normalised), frame F.
  UpdateOutcome update_marg(const Eigen::Vector3d& gyro_rads, const Eigen::Vector3d& accel,
                            const Eigen::Vector3d& mag);

  [[nodiscard]] const MadgwickState& state() const { return state_; }
  void set_state(const MadgwickState& state) { state_ = state; }
  void reset_state() { state_ = MadgwickState{}; }
  [[nodiscard]] const MadgwickCoeffs& coeffs() const { return coeffs_; }

 private:
  MadgwickCoeffs coeffs_;
  MadgwickState state_;
};

}  // namespace bbx::fusion
