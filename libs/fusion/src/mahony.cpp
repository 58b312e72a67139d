#include <bbx/fusion/mahony.hpp>

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace bbx::fusion {

std::vector<std::string> MahonyParams::validate() const {
  std::vector<std::string> r;
  if (!std::isfinite(kp) || kp <= 0.0 || kp > 100.0)
    r.push_back(fmt::format("mahony kp = {} rad/s: must be in (0, 100]", kp));
  if (!std::isfinite(ki) || ki < 0.0 || ki > 100.0)
    r.push_back(fmt::format("mahony ki = {} rad/s^2: must be in [0, 100]", ki));
  if (!std::isfinite(mag_weight) || mag_weight < 0.0 || mag_weight > 10.0)
    r.push_back(fmt::format("mahony mag_weight = {}: must be in [0, 10]", mag_weight));
  return r;
}

Mahony::Mahony(const MahonyParams& params, double sample_period_s, const MahonyState& initial)
    : state_(initial) {
  auto reasons = params.validate();
  if (!std::isfinite(sample_period_s) || sample_period_s <= 0.0 || sample_period_s > 10.0)
    reasons.push_back(fmt::format("sample_period_s = {}: must be in (0, 10] s", sample_period_s));
  if (!reasons.empty()) {
    std::string text = "invalid Mahony parameters:";
    for (const auto& r : reasons) text += " " + r + ";";
    throw std::invalid_argument(text);
  }
  coeffs_ = MahonyCoeffs{sample_period_s, params};
}

bool Mahony::update(const Eigen::Vector3d& gyro_rads, const Eigen::Vector3d& accel,
                    const Eigen::Vector3d& mag, bool use_mag) {
  const double a_norm = accel.norm();
  if (a_norm == 0.0) return false;
  const MahonyParams& p = coeffs_.p;
  Eigen::Quaterniond& q = state_.nwu_from_f;
  const Eigen::Quaterniond f_from_nwu = q.conjugate();
  // Estimated directions in F: up, and the field reference (horizontal part on north).
  const Eigen::Vector3d a = accel / a_norm;
  Eigen::Vector3d w_mes = a.cross(f_from_nwu * Eigen::Vector3d::UnitZ());
  const double m_norm = mag.norm();
  if (use_mag && m_norm > 0.0 && p.mag_weight > 0.0) {
    const Eigen::Vector3d m = mag / m_norm;
    const Eigen::Vector3d h = q * m;
    const Eigen::Vector3d ref(std::hypot(h.x(), h.y()), 0.0, h.z());
    w_mes += p.mag_weight * m.cross(f_from_nwu * ref);
  }
  const double dt = coeffs_.sample_period_s;
  if (p.ki > 0.0) state_.gyro_bias_rads -= (p.ki * dt) * w_mes;
  const Eigen::Vector3d half = (0.5 * dt) * (gyro_rads - state_.gyro_bias_rads + p.kp * w_mes);
  q = q * Eigen::Quaterniond(1.0, half.x(), half.y(), half.z());
  q.normalize();
  return true;
}

}  // namespace bbx::fusion
