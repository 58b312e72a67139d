// The bbx filter's update (equations: docs/fusion.md "The bbx filter").
#include <bbx/fusion/bbx_ahrs.hpp>

#include <algorithm>
#include <cmath>

#include <bbx/fusion/ecompass.hpp>

namespace bbx::fusion {
namespace {

// Gain of a first-order low-pass of time constant tau_s, running mean while t_s < tau_s.
double lp_gain(double dt_s, double tau_s, double t_s) {
  return dt_s / std::max(std::min(tau_s, t_s), dt_s);
}

// atan2(y, x) with a fast path for small angles (|y| <= 0.05 x: the series to y^5, error
// below 1e-9 rad), the usual case of a converged heading error.
double small_atan2(double y, double x) {
  if (x > 0.0 && std::abs(y) <= 0.05 * x) {
    const double r = y / x, r2 = r * r;
    return r * (1.0 - r2 * (1.0 / 3.0 - r2 * 0.2));
  }
  return std::atan2(y, x);
}

// Normalises a quaternion that is already near unit length (each update moves |q|^2 by
// O((w T)^2)): one Newton step for 1 / sqrt(n2) (relative error 3/8 (n2 - 1)^2, below 4e-9),
// exact normalisation only in the rare case of a larger deviation.
void renormalise(Eigen::Quaterniond& q) {
  const double n2 = q.squaredNorm();
  if (std::abs(n2 - 1.0) < 1e-4) q.coeffs() *= 1.5 - 0.5 * n2;
  else q.normalize();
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
  s.accel_i_agree_mps2 = s.accel_i_lp1_mps2;
  s.still_accel_mps2 = accel;
  s.mag_i_lp_uT = s.i_from_f * mag;
  s.mag_lp_s = 0.0;
  s.initialised = true;
  s.t_s = 0.0;
}

void BbxAhrs::update_rest(const Eigen::Vector3d& gyro_rads, const Eigen::Vector3d& accel_mps2,
                          BbxAhrsStep& step) {
  const BbxAhrsCoeffs& c = coeffs_;
  auto& s = state_;
  // Still: the gyro below its threshold and the accelerometer near its running mean over the
  // still interval so far (a low-pass instead would carry the motion before it: after a crash
  // or a hard stop it took ~1.5 s longer to settle, with the tilt left uncorrected meanwhile).
  const bool still = gyro_rads.squaredNorm() < c.rest_gyro2_rads2 &&
                     (s.still_s == 0.0 || (accel_mps2 - s.still_accel_mps2).squaredNorm() < c.rest_accel2_mps4);
  if (!still || s.still_s == 0.0) s.still_accel_mps2 = accel_mps2;
  else s.still_accel_mps2 += (c.dt_s / (s.still_s + c.dt_s)) * (accel_mps2 - s.still_accel_mps2);
  s.still_s = still ? s.still_s + c.dt_s : 0.0;
  if (s.still_s < c.p.rest_min_s) {
    s.bias_support_s -= c.k_bias_forget * s.bias_support_s;
    return;
  }
  step.at_rest = true;
  step.rest_started = s.still_s - c.dt_s < c.p.rest_min_s;
  // At rest the gyro measures its bias (plus noise and the earth rate, ~0.004 deg/s): running
  // mean over all supporting rest time, at most rest_bias_tau_s.
  s.bias_support_s += c.dt_s;
  s.gyro_bias_rads += lp_gain(c.dt_s, c.p.rest_bias_tau_s, s.bias_support_s) * (gyro_rads - s.gyro_bias_rads);
  s.gyro_bias_rads = clamp_abs(s.gyro_bias_rads, c.bias_max_rads);
}

bool BbxAhrs::correct_tilt(const Eigen::Vector3d& accel_mps2, const BbxAhrsStep& step,
                           Eigen::Vector3d& correction_e) {
  const BbxAhrsCoeffs& c = coeffs_;
  const BbxAhrsParams& p = c.p;
  auto& s = state_;
  if (p.accel_gate_mps2 > 0.0 && std::abs(accel_mps2.norm() - p.gravity_mps2) > p.accel_gate_mps2)
    return false;
  // Low-pass in frame i, where gravity is (almost) constant and a bounded velocity makes the
  // linear acceleration average to zero; then rotate the filtered "up" onto z (about a
  // horizontal axis only).
  double k = s.t_s >= 0.5 * p.tilt_tau_s ? c.k_tilt : lp_gain(c.dt_s, 0.5 * p.tilt_tau_s, s.t_s);
  const Eigen::Vector3d a_i = i_from_f_ * accel_mps2;
  // Agreement: the angle between the (short) low-passed specific force and the gravity estimate
  // below tilt_agree_deg, as |a x g|^2 < sin^2 |a|^2 |g|^2 (no root, no division).
  s.accel_i_agree_mps2 += c.k_agree_lp * (a_i - s.accel_i_agree_mps2);
  if (s.accel_i_agree_mps2.cross(s.accel_i_lp2_mps2).squaredNorm() <
      c.sin2_agree * s.accel_i_agree_mps2.squaredNorm() * s.accel_i_lp2_mps2.squaredNorm())
    k = std::max(k, c.k_tilt_agree);
  if (step.at_rest) k = std::max(k, c.k_tilt_rest);
  // A rest begins: the specific force is gravity alone, and its mean over the still interval
  // replaces what the low-pass remembers of the motion before (the start-up of Madgwick et al.
  // 2020 in spirit: a fresh, fast convergence where the data allow it, not a slow decay).
  if (step.rest_started) s.accel_i_lp1_mps2 = s.accel_i_lp2_mps2 = i_from_f_ * s.still_accel_mps2;
  s.accel_i_lp1_mps2 += k * (a_i - s.accel_i_lp1_mps2);
  s.accel_i_lp2_mps2 += k * (s.accel_i_lp1_mps2 - s.accel_i_lp2_mps2);
  const Eigen::Vector3d a_e = nwu_from_i_ * s.accel_i_lp2_mps2;
  // The rotation taking a_e onto z, about the horizontal axis a_e x z. Within 30 deg of "up"
  // (every update after the first few: each one removes the error, the next sees only what the
  // low-pass moved since) its small-angle form [1, a_y / 2a_z, -a_x / 2a_z, 0]: one division,
  // the angle right to second order, and what is left stays in a_e for the next update, so the
  // fixed point (a_e on z) is exact. Renormalised at the end of the update.
  const double ax = a_e.x(), ay = a_e.y(), az = a_e.z();
  const double e2 = ax * ax + ay * ay;
  double w = 1.0, x = 0.0, y = 0.0;
  if (az > 0.0 && 3.0 * e2 < az * az) {
    const double half_inv_z = 0.5 / az;
    x = ay * half_inv_z;
    y = -ax * half_inv_z;
  } else {  // exact: q ~ [|a_e| + a_e,z, a_e x z], |q|^2 = 2 |a_e| (|a_e| + a_e,z)
    const double norm_a = std::sqrt(e2 + az * az);
    if (!(norm_a + az > 1e-6 * norm_a)) return false;  // "up" pointing down: only at the start
    const double n = 1.0 / std::sqrt(2.0 * norm_a * (norm_a + az));
    w = (norm_a + az) * n;
    x = ay * n;
    y = -ax * n;
  }
  s.nwu_from_i = Eigen::Quaterniond(w, x, y, 0.0) * s.nwu_from_i;
  correction_e += Eigen::Vector3d(2.0 * x, 2.0 * y, 0.0);  // ~ angle * axis
  // The heading's doubt: the mean tilt step in motion over heading_doubt_s (at rest the tilt
  // is measured, not doubted: zero input).
  const Eigen::Vector2d tilt_step = step.at_rest ? Eigen::Vector2d::Zero() : Eigen::Vector2d(2.0 * x, 2.0 * y);
  s.tilt_doubt_rad += c.k_doubt * (tilt_step - s.tilt_doubt_rad);
  return true;
}

bool BbxAhrs::field_still_at_rest() {
  auto& s = state_;
  if (s.rest_mag_s == 0.0) s.rest_mag_i_uT = s.mag_i_lp_uT;
  // The angle between the horizontal parts (in frame i, about its vertical u) of the low-passed
  // field and of its mean over this rest, against the dip tolerance: a disturbance that turns
  // the field is caught long before its norm changes (3D angles shrink by cos dip).
  const Eigen::Vector3d u = nwu_from_i_.row(2).transpose();
  const Eigen::Vector3d now = s.mag_i_lp_uT - s.mag_i_lp_uT.dot(u) * u;
  const Eigen::Vector3d ref = s.rest_mag_i_uT - s.rest_mag_i_uT.dot(u) * u;
  const double dot = now.dot(ref);
  const double n2 = now.squaredNorm() * ref.squaredNorm();
  if (!(dot > 0.0 && dot * dot >= coeffs_.mag.cos_dip_tol * coeffs_.mag.cos_dip_tol * n2)) {
    s.mag_lp_s = 0.0;  // as a rejection: the heading waits for the low-pass to clear
    return false;
  }
  s.rest_mag_s += coeffs_.dt_s;
  s.rest_mag_i_uT += (coeffs_.dt_s / s.rest_mag_s) * (s.mag_i_lp_uT - s.rest_mag_i_uT);
  return true;
}

bool BbxAhrs::correct_heading(const Eigen::Vector3d& mag_uT, bool at_rest,
                              Eigen::Vector3d& correction_e) {
  const BbxAhrsCoeffs& c = coeffs_;
  const BbxAhrsParams& p = c.p;
  auto& s = state_;
  // Low-pass in frame i (noise; the field is constant there), then the tests and the heading on
  // it. After a rejection the heading waits 3 low-pass time constants, until the disturbed
  // samples have (95 %) left the low-pass. (A shorter low-pass for the tests alone rejects a
  // disturbance sooner but, on BROAD, rejects noise too: 0.2 s gave 2.11 deg, 1 s 1.96 deg, both
  // measured before the rest test below existed.)
  const double k = s.t_s >= p.mag_lp_tau_s ? c.k_mag_lp : lp_gain(c.dt_s, p.mag_lp_tau_s, s.t_s);
  s.mag_i_lp_uT += k * (i_from_f_ * mag_uT - s.mag_i_lp_uT);
  // nwu_from_i_ is from before the tilt correction of this update: the heading uses the
  // horizontal components, which a small tilt step changes only to second order.
  const Eigen::Vector3d m_e = nwu_from_i_ * s.mag_i_lp_uT;
  const double h2 = m_e.x() * m_e.x() + m_e.y() * m_e.y();
  if (!(h2 > 0.0025 * (h2 + m_e.z() * m_e.z()))) return false;  // field (almost) vertical
  if (!at_rest) s.rest_mag_s = 0.0;
  else if (!field_still_at_rest()) return false;
  const double h = std::sqrt(h2);
  const bool accepted = classify_field(s.mag, h, -m_e.z(), c.dt_s, /*learn=*/true, c.mag);
  s.mag_lp_s = accepted ? s.mag_lp_s + c.dt_s : 0.0;
  if (accepted && s.mag_lp_s < 3.0 * p.mag_lp_tau_s && s.t_s > s.mag_lp_s) return false;
  if (!accepted && s.mag.disturbed_s < p.mag_max_reject_s) return false;
  const double max_step = c.max_heading_step_rad * (accepted ? 1.0 : p.mag_rejected_rate_factor);
  // Gain: the running one (a running mean at the start), or the rest one if larger. cos_sat:
  // the precomputed saturation angle, for the two constant gains at the full rate only.
  double kh = c.k_heading, cos_sat = c.cos_heading_sat;
  if (s.t_s < p.heading_tau_s) kh = lp_gain(c.dt_s, p.heading_tau_s, s.t_s), cos_sat = -2.0;
  if (at_rest && c.k_heading_rest > kh) kh = c.k_heading_rest, cos_sat = c.cos_heading_sat_rest;
  if (!accepted) cos_sat = -2.0;
  // Heading error psi = atan2(m_e,y, m_e,x): the horizontal field should point to magnetic
  // north (+x of nwu). Beyond the saturation angle the clamp leaves only its sign.
  double step = m_e.x() < cos_sat * h
                    ? (m_e.y() >= 0.0 ? -max_step : max_step)
                    : std::clamp(-small_atan2(m_e.y(), m_e.x()) * kh, -max_step, max_step);
  // In motion: a tilt the accelerometer has just moved (net D over heading_doubt_s) is in doubt,
  // and with it the field's horizontal direction (by D tan(dip)): the step (gain and rate bound
  // alike, so the saturation shortcut above holds) times 1 / (1 + (D / heading_doubt_deg)^2).
  if (!at_rest) step /= 1.0 + c.inv_doubt2 * s.tilt_doubt_rad.squaredNorm();
  // Rz(step) to first order; renormalised at the end of the update.
  s.nwu_from_i = Eigen::Quaterniond(1.0, 0.0, 0.0, 0.5 * step) * s.nwu_from_i;
  // Vertical-axis bias from the accepted field's corrections only.
  if (accepted) correction_e.z() += step;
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
  update_rest(gyro_rads, accel_mps2, step);
  // Strapdown integration of the bias-corrected gyro, i_from_f <- i_from_f (x) [1, w dt / 2].
  const Eigen::Vector3d half = (0.5 * dt) * (gyro_rads - s.gyro_bias_rads);
  s.i_from_f = s.i_from_f * Eigen::Quaterniond(1.0, half.x(), half.y(), half.z());
  renormalise(s.i_from_f);
  i_from_f_ = s.i_from_f.toRotationMatrix();
  nwu_from_i_ = s.nwu_from_i.toRotationMatrix();
  Eigen::Vector3d correction_e = Eigen::Vector3d::Zero();
  step.accel_used = correct_tilt(accel_mps2, step, correction_e);
  if (use_mag && mag_uT.squaredNorm() > 0.0) step.mag_used = correct_heading(mag_uT, step.at_rest, correction_e);
  // In motion the corrections' mean rate is the bias error (Mahony2008 (13)): horizontal axes
  // from the tilt, the vertical from an accepted field.
  if (!step.at_rest && coeffs_.k_motion_bias > 0.0 && s.t_s > coeffs_.p.tilt_tau_s &&
      s.t_s > coeffs_.p.heading_tau_s) {
    s.gyro_bias_rads -= (coeffs_.k_motion_bias / dt) * (s.nwu_from_f.conjugate() * correction_e);
    s.gyro_bias_rads = clamp_abs(s.gyro_bias_rads, coeffs_.bias_max_rads);
  }
  renormalise(s.nwu_from_i);
  s.nwu_from_f = s.nwu_from_i * s.i_from_f;
  s.t_s += dt;
  return step;
}

}  // namespace bbx::fusion
