#include <bbx/fusion/madgwick.hpp>

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace bbx::fusion {
namespace {

// q (x) [0 w]: the gyro term of Madgwick2010 (12) (before the factor 1/2); the Hamilton product
// of thesis 2.33 with a pure quaternion.
Eigen::Vector4d product_with_pure(const Eigen::Vector4d& q, const Eigen::Vector3d& w) {
  return {-q[1] * w[0] - q[2] * w[1] - q[3] * w[2], q[0] * w[0] + q[2] * w[2] - q[3] * w[1],
          q[0] * w[1] - q[1] * w[2] + q[3] * w[0], q[0] * w[2] + q[1] * w[1] - q[2] * w[0]};
}

// 1 / sqrt(x) as sqrt(x) * (1 / x): the square root and the division run in parallel, which
// shortens the update's dependency chain (bench/README.md); differs from 1/sqrt(x) by an ulp.
inline double inv_sqrt(double x) { return std::sqrt(x) * (1.0 / x); }

// Madgwick2010 (42), Madgwick2010 (43): q_dot = 1/2 q (x) w - beta * grad / |grad|, Euler
// step, renormalise. A zero gradient
// (0/0 in MATLAB) leaves only the gyro term.
Eigen::Vector4d integrate(const Eigen::Vector4d& q, const Eigen::Vector3d& gyro_rads,
                          const Eigen::Vector4d& grad, const MadgwickCoeffs& c) {
  Eigen::Vector4d q_dot = 0.5 * product_with_pure(q, gyro_rads);
  const double grad_sq = grad.squaredNorm();
  if (grad_sq > 0.0) q_dot -= (c.beta * inv_sqrt(grad_sq)) * grad;
  const Eigen::Vector4d q_next = q + q_dot * c.sample_period_s;
  return q_next * inv_sqrt(q_next.squaredNorm());
}

Eigen::Vector4d wxyz(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }
Eigen::Quaterniond quat(const Eigen::Vector4d& v) { return Eigen::Quaterniond(v[0], v[1], v[2], v[3]); }

}  // namespace

std::vector<std::string> MadgwickParams::validate() const {
  std::vector<std::string> reasons;
  if (!std::isfinite(beta) || beta <= 0.0 || beta > 10.0)
    reasons.push_back(fmt::format("beta = {} rad/s: must be in (0, 10]", beta));
  return reasons;
}

MadgwickCoeffs make_madgwick_coeffs(const MadgwickParams& params, double sample_period_s) {
  auto reasons = params.validate();
  if (!std::isfinite(sample_period_s) || sample_period_s <= 0.0 || sample_period_s > 10.0)
    reasons.push_back(fmt::format("sample_period_s = {}: must be in (0, 10] s", sample_period_s));
  if (!reasons.empty()) {
    std::string text = "invalid Madgwick parameters:";
    for (const auto& r : reasons) text += " " + r + ";";
    throw std::invalid_argument(text);
  }
  return MadgwickCoeffs{sample_period_s, params.beta};
}

Madgwick::Madgwick(const MadgwickParams& params, double sample_period_s,
                   const MadgwickState& initial)
    : coeffs_(make_madgwick_coeffs(params, sample_period_s)), state_(initial) {}

UpdateOutcome Madgwick::update_imu(const Eigen::Vector3d& gyro_rads, const Eigen::Vector3d& accel) {
  const double a_norm = accel.norm();
  if (a_norm == 0.0) return UpdateOutcome::skipped_zero_accel;
  const Eigen::Vector3d a = accel * (1.0 / a_norm);
  const Eigen::Vector4d q = wxyz(state_.nwu_from_f);

  // Madgwick2010 (25), Madgwick2010 (26) with g = [0 0 0 1]: f_g = q* (x) g (x) q - a, and its
  // Jacobian.
  const Eigen::Vector3d f{2.0 * (q[1] * q[3] - q[0] * q[2]) - a[0],
                          2.0 * (q[0] * q[1] + q[2] * q[3]) - a[1],
                          2.0 * (0.5 - q[1] * q[1] - q[2] * q[2]) - a[2]};
  Eigen::Matrix<double, 3, 4> j;
  j << -2.0 * q[2], 2.0 * q[3], -2.0 * q[0], 2.0 * q[1],  //
      2.0 * q[1], 2.0 * q[0], 2.0 * q[3], 2.0 * q[2],      //
      0.0, -4.0 * q[1], -4.0 * q[2], 0.0;
  const Eigen::Vector4d grad = j.transpose() * f;  // Madgwick2010 (20), Madgwick2010 (34)

  state_.nwu_from_f = quat(integrate(q, gyro_rads, grad, coeffs_));
  return UpdateOutcome::updated;
}

UpdateOutcome Madgwick::update_marg(const Eigen::Vector3d& gyro_rads, const Eigen::Vector3d& accel,
                                    const Eigen::Vector3d& mag) {
  // Written in scalars (one update is latency-bound; see bench/README.md), term for term the
  // same expressions as the MATLAB class.
  const double a_norm = accel.norm();
  if (a_norm == 0.0) return UpdateOutcome::skipped_zero_accel;
  const double m_norm = mag.norm();
  if (m_norm == 0.0) return UpdateOutcome::skipped_zero_mag;
  const double a_inv = 1.0 / a_norm, m_inv = 1.0 / m_norm;
  const double ax = accel[0] * a_inv, ay = accel[1] * a_inv, az = accel[2] * a_inv;
  const double mx = mag[0] * m_inv, my = mag[1] * m_inv, mz = mag[2] * m_inv;
  const Eigen::Quaterniond& qs = state_.nwu_from_f;
  const double q0 = qs.w(), q1 = qs.x(), q2 = qs.y(), q3 = qs.z();

  // Madgwick2010 (45), Madgwick2010 (46): measured field in earth coordinates,
  // h = q (x) [0 m] (x) q*, then the reference
  // b = [0 bx 0 bz] with bx = |h_xy| (all horizontal field on nwu x) and bz = h_z.
  const double hx = 2.0 * (mx * (0.5 - q2 * q2 - q3 * q3) + my * (q1 * q2 - q0 * q3) +
                           mz * (q1 * q3 + q0 * q2));
  const double hy = 2.0 * (mx * (q1 * q2 + q0 * q3) + my * (0.5 - q1 * q1 - q3 * q3) +
                           mz * (q2 * q3 - q0 * q1));
  const double bz = 2.0 * (mx * (q1 * q3 - q0 * q2) + my * (q2 * q3 + q0 * q1) +
                           mz * (0.5 - q1 * q1 - q2 * q2));
  const double bx = std::sqrt(hx * hx + hy * hy);

  // Madgwick2010 (25) (gravity) stacked over Madgwick2010 (29) (field), Madgwick2010 (33); note
  // the factor 2 on every bx/bz term,
  // which the C version drops.
  const double f1 = 2.0 * (q1 * q3 - q0 * q2) - ax;
  const double f2 = 2.0 * (q0 * q1 + q2 * q3) - ay;
  const double f3 = 2.0 * (0.5 - q1 * q1 - q2 * q2) - az;
  const double f4 = 2.0 * bx * (0.5 - q2 * q2 - q3 * q3) + 2.0 * bz * (q1 * q3 - q0 * q2) - mx;
  const double f5 = 2.0 * bx * (q1 * q2 - q0 * q3) + 2.0 * bz * (q0 * q1 + q2 * q3) - my;
  const double f6 = 2.0 * bx * (q0 * q2 + q1 * q3) + 2.0 * bz * (0.5 - q1 * q1 - q2 * q2) - mz;

  // Gradient J^T f (Madgwick2010 (34)) with the Jacobians of Madgwick2010 (26) and
  // Madgwick2010 (30), one column of J^T per line.
  const Eigen::Vector4d grad{
      -2.0 * q2 * f1 + 2.0 * q1 * f2 - 2.0 * bz * q2 * f4 + (-2.0 * bx * q3 + 2.0 * bz * q1) * f5 +
          2.0 * bx * q2 * f6,
      2.0 * q3 * f1 + 2.0 * q0 * f2 - 4.0 * q1 * f3 + 2.0 * bz * q3 * f4 +
          (2.0 * bx * q2 + 2.0 * bz * q0) * f5 + (2.0 * bx * q3 - 4.0 * bz * q1) * f6,
      -2.0 * q0 * f1 + 2.0 * q3 * f2 - 4.0 * q2 * f3 + (-4.0 * bx * q2 - 2.0 * bz * q0) * f4 +
          (2.0 * bx * q1 + 2.0 * bz * q3) * f5 + (2.0 * bx * q0 - 4.0 * bz * q2) * f6,
      2.0 * q1 * f1 + 2.0 * q2 * f2 + (-4.0 * bx * q3 + 2.0 * bz * q1) * f4 +
          (-2.0 * bx * q0 + 2.0 * bz * q2) * f5 + 2.0 * bx * q1 * f6};

  state_.nwu_from_f = quat(integrate(Eigen::Vector4d(q0, q1, q2, q3), gyro_rads, grad, coeffs_));
  return UpdateOutcome::updated;
}

}  // namespace bbx::fusion
