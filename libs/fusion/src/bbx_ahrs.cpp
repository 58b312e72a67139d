// The bbx filter's update (equations: docs/fusion.md "The bbx filter").
#include <bbx/fusion/bbx_ahrs.hpp>

#include <algorithm>
#include <cmath>

#include <bbx/fusion/ecompass.hpp>

namespace bbx::fusion {
namespace {

constexpr double rad_per_deg = 3.14159265358979323846 / 180.0;

// Gain of a first-order low-pass of time constant tau_s, running mean while t_s < tau_s.
double lp_gain(double dt_s, double tau_s, double t_s) {
  return dt_s / std::max(std::min(tau_s, t_s), dt_s);
}

Eigen::Vector3d clamp_abs(const Eigen::Vector3d& v, double limit) {
  return v.cwiseMax(-limit).cwiseMin(limit);
}

}  // namespace

BbxAhrs::BbxAhrs(const BbxAhrsParams& params, double sample_period_s, const BbxAhrsState& initial)
    : coeffs_(make_bbx_ahrs_coeffs(params, sample_period_s)), state_(initial) {}

void BbxAhrs::initialise(const Eigen::Vector3d& accel, const Eigen::Vector3d& mag, bool use_mag) {
  auto& s = state_;
  if (!s.initialised) {  // else: the attitude was given (e.g. an e-compass window)
    s.nwu_from_f = Eigen::Quaterniond::FromTwoVectors(accel, Eigen::Vector3d::UnitZ());
    if (use_mag && accel.cross(mag).norm() > 0.1 * accel.norm() * mag.norm())
      s.nwu_from_f = ecompass_nwu_from_f(accel, mag);
  }
  s.nwu_from_f.normalize();
  s.i_from_f = s.nwu_from_f;  // frame i starts as nwu
  s.nwu_from_i = Eigen::Quaterniond::Identity();
  s.accel_i_lp1_mps2 = s.i_from_f * accel;
  s.accel_i_lp2_mps2 = s.accel_i_lp1_mps2;
  s.accel_lp_mps2 = accel;
  s.mag_i_lp_uT = s.i_from_f * mag;
  s.mag_lp_s = 0.0;
  s.initialised = true;
  s.t_s = 0.0;
}

bool BbxAhrs::update_rest(const Eigen::Vector3d& gyro_rads, const Eigen::Vector3d& accel_mps2) {
  const BbxAhrsParams& p = coeffs_.p;
  const double dt = coeffs_.dt_s;
  auto& s = state_;
  s.accel_lp_mps2 += std::min(1.0, dt / p.rest_lp_tau_s) * (accel_mps2 - s.accel_lp_mps2);
  const bool still = gyro_rads.norm() < p.rest_gyro_dps * rad_per_deg &&
                     (accel_mps2 - s.accel_lp_mps2).norm() < p.rest_accel_mps2;
  s.still_s = still ? s.still_s + dt : 0.0;
  if (s.still_s < p.rest_min_s) {
    s.rest_s = 0.0;
    return false;
  }
  // At rest the gyro measures its bias (plus noise and the earth rate, ~0.004 deg/s).
  s.rest_s += dt;
  s.gyro_bias_rads += lp_gain(dt, p.rest_bias_tau_s, s.rest_s) * (gyro_rads - s.gyro_bias_rads);
  s.gyro_bias_rads = clamp_abs(s.gyro_bias_rads, p.bias_max_dps * rad_per_deg);
  return true;
}

bool BbxAhrs::correct_tilt(const Eigen::Vector3d& accel_mps2, bool at_rest) {
  const BbxAhrsParams& p = coeffs_.p;
  const double dt = coeffs_.dt_s;
  auto& s = state_;
  if (p.accel_gate_mps2 > 0.0 && std::abs(accel_mps2.norm() - p.gravity_mps2) > p.accel_gate_mps2)
    return false;
  // Low-pass in frame i, where gravity is (almost) constant and a bounded velocity makes the
  // linear acceleration average to zero; then rotate the filtered "up" onto z (about a
  // horizontal axis only).
  const double k = lp_gain(dt, 0.5 * p.tilt_tau_s, s.t_s);
  s.accel_i_lp1_mps2 += k * (s.i_from_f * accel_mps2 - s.accel_i_lp1_mps2);
  s.accel_i_lp2_mps2 += k * (s.accel_i_lp1_mps2 - s.accel_i_lp2_mps2);
  const Eigen::Vector3d a_e = s.nwu_from_i * s.accel_i_lp2_mps2;
  const double h = std::hypot(a_e.x(), a_e.y());
  if (!(h > 0.0)) return true;
  const double angle = std::atan2(h, a_e.z());
  const Eigen::Vector3d axis(a_e.y() / h, -a_e.x() / h, 0.0);  // a_e x z, normalised
  const Eigen::Quaterniond d(Eigen::AngleAxisd(angle, axis));
  s.nwu_from_i = d * s.nwu_from_i;
  // The corrections' mean rate is the bias error (Mahony2008 (13)), horizontal axes only.
  if (!at_rest && p.motion_bias_tau_s > 0.0 && s.t_s > p.tilt_tau_s) {
    const Eigen::Vector3d rate_e = (angle / dt) * axis;
    s.gyro_bias_rads -= (dt / p.motion_bias_tau_s) * (s.nwu_from_f.conjugate() * rate_e);
    s.gyro_bias_rads = clamp_abs(s.gyro_bias_rads, p.bias_max_dps * rad_per_deg);
  }
  return true;
}

bool BbxAhrs::correct_heading(const Eigen::Vector3d& mag_uT, bool at_rest) {
  const BbxAhrsParams& p = coeffs_.p;
  const double dt = coeffs_.dt_s;
  auto& s = state_;
  // Low-pass in frame i (noise; the field is constant there), then the tests and the heading on
  // it. After a rejection the heading waits 3 low-pass time constants, until the disturbed
  // samples have (95 %) left the low-pass.
  s.mag_i_lp_uT += lp_gain(dt, p.mag_lp_tau_s, s.t_s) * (s.i_from_f * mag_uT - s.mag_i_lp_uT);
  const Eigen::Vector3d m_e = s.nwu_from_i * s.mag_i_lp_uT;
  const double h = std::hypot(m_e.x(), m_e.y());
  const double norm = m_e.norm();
  if (!(h > 0.05 * norm)) return false;  // field (almost) vertical: heading unobservable
  const bool accepted = classify_field(s.mag, norm, std::atan2(-m_e.z(), h), dt,
                                       /*learn=*/true, p.mag);
  s.mag_lp_s = accepted ? s.mag_lp_s + dt : 0.0;
  if (accepted && s.mag_lp_s < 3.0 * p.mag_lp_tau_s && s.t_s > s.mag_lp_s) return false;
  if (!accepted && s.mag.disturbed_s < p.mag_max_reject_s) return false;
  const double max_rate =
      p.heading_max_rate_dps * rad_per_deg * (accepted ? 1.0 : p.mag_rejected_rate_factor);
  // Heading error: the horizontal field should point to magnetic north (+x of nwu).
  const double psi = std::atan2(m_e.y(), m_e.x());
  const double step = std::clamp(-psi * lp_gain(dt, p.heading_tau_s, s.t_s), -max_rate * dt,
                                 max_rate * dt);
  s.nwu_from_i = Eigen::Quaterniond(std::cos(0.5 * step), 0.0, 0.0, std::sin(0.5 * step)) *
                 s.nwu_from_i;
  // Vertical-axis bias from the heading corrections, like the tilt's (accepted field only).
  if (accepted && !at_rest && p.motion_bias_tau_s > 0.0 && s.t_s > p.heading_tau_s) {
    const Eigen::Vector3d rate_e(0.0, 0.0, step / dt);
    s.gyro_bias_rads -= (dt / p.motion_bias_tau_s) * (s.nwu_from_f.conjugate() * rate_e);
    s.gyro_bias_rads = clamp_abs(s.gyro_bias_rads, p.bias_max_dps * rad_per_deg);
  }
  return true;
}

BbxAhrsStep BbxAhrs::update(const Eigen::Vector3d& gyro_rads, const Eigen::Vector3d& accel_mps2,
                            const Eigen::Vector3d& mag_uT, bool use_mag) {
  BbxAhrsStep step;
  auto& s = state_;
  if (s.t_s == 0.0) {  // first update: set up the attitude (unless given) and the filters
    if (accel_mps2.norm() == 0.0) return step;
    initialise(accel_mps2, mag_uT, use_mag && mag_uT.norm() > 0.0);
  }
  const double dt = coeffs_.dt_s;
  step.at_rest = update_rest(gyro_rads, accel_mps2);
  // Strapdown integration of the bias-corrected gyro, i_from_f <- i_from_f (x) [1, w dt / 2].
  const Eigen::Vector3d half = (0.5 * dt) * (gyro_rads - s.gyro_bias_rads);
  s.i_from_f = (s.i_from_f * Eigen::Quaterniond(1.0, half.x(), half.y(), half.z())).normalized();
  step.accel_used = correct_tilt(accel_mps2, step.at_rest);
  if (use_mag && mag_uT.squaredNorm() > 0.0) step.mag_used = correct_heading(mag_uT, step.at_rest);
  s.nwu_from_i.normalize();
  s.nwu_from_f = s.nwu_from_i * s.i_from_f;
  s.t_s += dt;
  return step;
}

}  // namespace bbx::fusion
