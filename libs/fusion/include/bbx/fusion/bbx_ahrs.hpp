#pragma once
// bbx's own attitude filter ("bbx", docs/fusion.md "The bbx filter"): a complementary filter
// whose gravity and heading corrections are decoupled, with gyro-bias estimation at rest and in
// motion, accelerometer gating and magnetic-disturbance rejection. Designed from the ideas of
// Laidig & Seel 2023 (VQF: decoupled inclination/heading corrections, rest detection, magnetic
// disturbance detection by field norm and dip), Mahony et al. 2008 (integral bias feedback of the
// correction, Mahony2008 (13)) and Madgwick et al. 2020 (acceleration and magnetic rejection with a
// bounded recovery); the equations are written out in docs/fusion.md, not taken from any code.
//
//  - tilt: the accelerometer, rotated into the earth frame, is compared with "up"; the estimate
//    is rotated about a horizontal axis only, at rate (error angle) / tilt_tau_s (faster while
//    the accelerometer agrees with the estimate to a fraction of a degree).
//  - heading: the horizontal part of the magnetometer, in the earth frame, is compared with
//    magnetic north; the estimate is rotated about the vertical only, so the magnetometer never
//    tilts the attitude. Its step shrinks while the accelerometer has recently moved the tilt (a
//    tilt error reaches the measured heading, times tan(dip)).
//  - bias: at rest, the running mean of the gyro over all supporting rest time; in motion, the
//    integral of the corrections (only the axes each sensor observes: horizontal from the
//    accelerometer, vertical from the magnetometer).
//  - at rest: shorter time constants (no linear acceleration to average out), and the field
//    may not turn in frame i (the gyro saw no rotation), else it is a disturbance.
//
// Split as Params (tuning, rate independent) / Coeffs (derived once for a sample period) /
// State (everything that evolves; restorable). The quaternion is nwu_from_f as Madgwick's
// (docs/conventions.md "Quaternions"). Accelerometer in m/s^2, magnetometer in uT (the gates are
// physical), gyro in rad/s, all in frame F.
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include <bbx/fusion/mag_disturbance.hpp>

namespace bbx::fusion {

struct BbxAhrsParams {
  /// Time constant of the inclination correction [s], (0.01, 1000]: the accelerometer is
  /// low-passed in the gyro's quasi-inertial frame by two first-order stages of tilt_tau_s / 2
  /// each. Longer: linear acceleration is averaged out over more time (less tilt error in
  /// motion), gyro errors persist longer.
  double tilt_tau_s = 4.0;
  /// Time constant of the heading correction [s], (0.01, 1000]. Longer: magnetic noise and
  /// short disturbances matter less, gyro heading drift is corrected more slowly.
  double heading_tau_s = 15.0;
  /// Largest heading correction rate [deg/s], (0, 180]. Bounds what one wrong field can do to
  /// the heading in a given time.
  double heading_max_rate_dps = 2.0;
  /// Tilt doubt [deg], (0, 90]: the heading step in motion is divided by 1 + (D / this)^2, where
  /// D is the net tilt correction of the last heading_doubt_s (the accelerometer moving the tilt
  /// away from the gyro's: a sustained acceleration, or the recovery from one), which reaches the
  /// measured heading times tan(dip). Smaller: the heading waits for a steadier tilt.
  double heading_doubt_deg = 3.0;
  /// Time constant over which D is taken [s], (0.1, 1000].
  double heading_doubt_s = 10.0;

  /// Accelerometer gate [m/s^2], 0 (off) or (0, 1000]: samples with | |a| - g | above this do
  /// not enter the low-pass. Off by default: the low-pass relies on the linear acceleration
  /// averaging to zero, and dropping the large samples leaves a biased subset (BROAD fast
  /// translation: 0.9 deg total RMSE without a gate, 27 deg with a 50 m/s^2 gate).
  double accel_gate_mps2 = 0.0;
  /// Nominal gravity [m/s^2], [9.7, 9.9]: the gate's reference.
  double gravity_mps2 = 9.80665;
  /// Agreement angle [deg], 0 (off) or (0, 10]: while the accelerometer (low-passed with
  /// tilt_agree_lp_tau_s [s], (0, 10]) is within this angle of the estimated gravity in frame i,
  /// the tilt time constant is at most tilt_agree_tau_s [s], (0.01, 1000]. It then holds at most
  /// this much linear acceleration (g sin angle), so the faster gain can take in no more tilt
  /// error than the angle, while it removes the gyro's scale and misalignment errors during a
  /// rotation before they grow.
  double tilt_agree_deg = 0.2;
  double tilt_agree_tau_s = 1.0;
  double tilt_agree_lp_tau_s = 0.3;

  /// Time constants of the inclination and heading corrections while at rest [s], (0.01, 1000]
  /// (used when shorter than the running ones). At rest the accelerometer measures gravity
  /// alone and the gyro adds nothing, so the only reason for a long time constant (averaging
  /// out linear acceleration, and gyro-integrated heading during motion) is gone: the errors a
  /// motion left behind (gyro scale and misalignment) are removed in seconds, the averaging of
  /// sensor noise still takes many samples.
  double rest_tilt_tau_s = 0.5;
  double rest_heading_tau_s = 0.5;

  /// Rest detection: |gyro| below this [deg/s], (0, 90] ...
  double rest_gyro_dps = 2.0;
  /// ... and |accel - its mean since the gyro became still| below this [m/s^2], (0, 10] (the
  /// mean of the still interval, not a low-pass: the motion before it leaves no lag) ...
  double rest_accel_mps2 = 0.5;
  /// ... for at least this long [s], [0, 60]: then the device is at rest. At the start of a
  /// rest the tilt low-pass restarts from the still interval's mean (gravity alone).
  double rest_min_s = 0.5;
  /// Longest averaging time of the gyro bias at rest [s], (0.01, 1000]. The estimate is the
  /// running mean over the rest time that supports it (bias_support_s: all rests, forgotten
  /// with bias_forget_s), so a rest right after a long one hardly moves it and the first rest
  /// after a long motion already gives a usable bias; this caps the averaging for slow drifts.
  double rest_bias_tau_s = 3.0;
  /// Time constant with which the support of the rest bias is forgotten in motion [s],
  /// (0.1, 1e6]: the time over which the bias may drift (temperature) by its own noise.
  double bias_forget_s = 100.0;
  /// Time constant with which the bias follows the corrections in motion [s], (1, 1e6] or 0 to
  /// estimate the bias only at rest. Shorter: faster bias tracking, more bias noise from
  /// accelerations and field errors.
  double motion_bias_tau_s = 1000.0;
  /// Largest bias estimate per axis [deg/s], (0, 90]: the plausibility limit of the estimate.
  double bias_max_dps = 2.0;

  /// Time constant of the magnetometer low-pass in frame i [s], (0, 100]: averages sensor
  /// noise before the disturbance tests and the heading correction; longer delays detection.
  double mag_lp_tau_s = 1.0;
  /// Magnetic disturbance detection (norm and dip against a learned reference).
  MagDisturbanceParams mag;
  /// After this long rejected [s], (0, 1e6], heading corrections resume with
  /// heading_max_rate_dps * mag_rejected_rate_factor, so the heading is bounded even if the
  /// reference is wrong.
  double mag_max_reject_s = 60.0;
  /// See mag_max_reject_s [-], [0, 1].
  double mag_rejected_rate_factor = 0.1;

  [[nodiscard]] std::vector<std::string> validate() const;
};

struct BbxAhrsCoeffs {
  double dt_s = 0.01;
  BbxAhrsParams p;
  // Derived once (per-update divisions and trigonometry are the cost, bench/README.md).
  double k_tilt = 0.0, k_heading = 0.0, k_mag_lp = 0.0;  ///< dt / tau
  double k_tilt_rest = 0.0, k_heading_rest = 0.0;         ///< dt / tau at rest
  double k_tilt_agree = 0.0, k_agree_lp = 0.0;            ///< dt / tau while agreeing, its low-pass
  double sin2_agree = 0.0;  ///< sin^2(tilt_agree_deg), -1 if off
  double k_doubt = 0.0;     ///< dt / heading_doubt_s
  /// 1 / (k_doubt heading_doubt_rad)^2: (|D mean step| ...)^2 -> (D / heading_doubt_deg)^2.
  double inv_doubt2 = 0.0;
  double k_bias_forget = 0.0;                                              ///< dt / bias_forget_s
  /// cos of the heading error beyond which k_heading (k_heading_rest) times the error exceeds
  /// max_heading_step_rad, so only its sign matters; -2 if it never does.
  double cos_heading_sat = -2.0, cos_heading_sat_rest = -2.0;
  double k_motion_bias = 0.0;  ///< dt / motion_bias_tau_s, 0 if off
  double rest_gyro2_rads2 = 0.0, rest_accel2_mps4 = 0.0;  ///< squared thresholds
  double bias_max_rads = 0.0, max_heading_step_rad = 0.0;
  MagDisturbanceCoeffs mag;
};

/// Throws std::invalid_argument listing every reason if params or sample period are unusable.
[[nodiscard]] BbxAhrsCoeffs make_bbx_ahrs_coeffs(const BbxAhrsParams& params,
                                                 double sample_period_s);

struct BbxAhrsState {
  /// The output: nwu_from_i * i_from_f.
  Eigen::Quaterniond nwu_from_f = Eigen::Quaterniond::Identity();
  /// Strapdown integration of the bias-corrected gyro alone (frame i: quasi-inertial, drifts
  /// only with the residual bias) ...
  Eigen::Quaterniond i_from_f = Eigen::Quaterniond::Identity();
  /// ... and the accumulated inclination and heading corrections.
  Eigen::Quaterniond nwu_from_i = Eigen::Quaterniond::Identity();
  /// false: the first update (t_s == 0) sets the attitude from accel (+ mag); true: from nwu_from_f.
  bool initialised = false;
  Eigen::Vector3d gyro_bias_rads = Eigen::Vector3d::Zero();
  /// Specific force in frame i, low-passed twice (critically damped second order).
  Eigen::Vector3d accel_i_lp1_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_i_lp2_mps2 = Eigen::Vector3d::Zero();
  /// Specific force in frame i, low-passed with tilt_agree_lp_tau_s (the agreement test).
  Eigen::Vector3d accel_i_agree_mps2 = Eigen::Vector3d::Zero();
  /// Mean of the accelerometer (frame F) over the current still interval (rest detection).
  Eigen::Vector3d still_accel_mps2 = Eigen::Vector3d::Zero();
  /// Mean per-update tilt correction in motion (earth x, y rotation vector [rad]) over
  /// heading_doubt_s: the net tilt movement behind the heading's doubt.
  Eigen::Vector2d tilt_doubt_rad = Eigen::Vector2d::Zero();
  Eigen::Vector3d mag_i_lp_uT = Eigen::Vector3d::Zero();     ///< field in frame i, low-passed
  double mag_lp_s = 0.0;  ///< time the field has been accepted without a break
  /// Field in frame i averaged over the current rest (running mean) and the time behind it: at
  /// rest the field may not turn in frame i (no rotation the gyro saw), so a turn is a disturbance.
  Eigen::Vector3d rest_mag_i_uT = Eigen::Vector3d::Zero();
  double rest_mag_s = 0.0;
  double still_s = 0.0;  ///< how long the rest conditions have held
  double bias_support_s = 0.0;  ///< rest time behind the bias estimate, forgotten in motion
  double t_s = 0.0;      ///< time since initialisation
  MagReference mag;
};

/// What one update did, for diagnostics and tests.
struct BbxAhrsStep {
  bool accel_used = false;
  bool mag_used = false;
  bool at_rest = false;
  bool rest_started = false;  ///< this update began a rest (the tilt low-pass restarted)
};

class BbxAhrs {
 public:
  explicit BbxAhrs(const BbxAhrsParams& params, double sample_period_s,
                   const BbxAhrsState& initial = {});

  /// One step with gyro [rad/s], accel [m/s^2] and, if use_mag, mag [uT] (frame F).
  BbxAhrsStep update(const Eigen::Vector3d& gyro_rads, const Eigen::Vector3d& accel_mps2,
                     const Eigen::Vector3d& mag_uT, bool use_mag);

  [[nodiscard]] const BbxAhrsState& state() const { return state_; }
  void set_state(const BbxAhrsState& state) { state_ = state; }
  [[nodiscard]] const BbxAhrsCoeffs& coeffs() const { return coeffs_; }

 private:
  void initialise(const Eigen::Vector3d& accel, const Eigen::Vector3d& mag, bool use_mag);
  // Rest detection and the rest bias; sets step.at_rest and step.rest_started.
  void update_rest(const Eigen::Vector3d& gyro_rads, const Eigen::Vector3d& accel_mps2, BbxAhrsStep& step);
  // Apply one correction each; add its rotation vector (earth frame) to correction_e.
  bool correct_tilt(const Eigen::Vector3d& accel_mps2, const BbxAhrsStep& step, Eigen::Vector3d& correction_e);
  bool correct_heading(const Eigen::Vector3d& mag_uT, bool at_rest, Eigen::Vector3d& correction_e);
  // At rest: false (and the field treated as rejected) if it turned in frame i.
  bool field_still_at_rest();

  BbxAhrsCoeffs coeffs_;
  BbxAhrsState state_;
  // Rotation matrices of this update's i_from_f and nwu_from_i (one conversion, several uses).
  Eigen::Matrix3d i_from_f_ = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d nwu_from_i_ = Eigen::Matrix3d::Identity();
};

}  // namespace bbx::fusion
