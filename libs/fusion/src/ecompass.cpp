#include <bbx/fusion/ecompass.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>

namespace bbx::fusion {

std::vector<std::string> EcompassParams::validate() const {
  std::vector<std::string> reasons;
  if (!std::isfinite(window_s) || window_s <= 0.0)
    reasons.push_back(fmt::format("ecompass window_s = {}: must be > 0", window_s));
  if (!std::isfinite(max_gyro_rads) || max_gyro_rads <= 0.0)
    reasons.push_back(fmt::format("ecompass max_gyro_rads = {}: must be > 0", max_gyro_rads));
  if (!std::isfinite(max_accel_norm_rel_std) || max_accel_norm_rel_std <= 0.0)
    reasons.push_back(
        fmt::format("ecompass max_accel_norm_rel_std = {}: must be > 0", max_accel_norm_rel_std));
  if (!std::isfinite(min_accel_mag_angle_deg) || min_accel_mag_angle_deg < 0.0 ||
      min_accel_mag_angle_deg >= 90.0)
    reasons.push_back(fmt::format("ecompass min_accel_mag_angle_deg = {}: must be in [0, 90)",
                                  min_accel_mag_angle_deg));
  return reasons;
}

Eigen::Quaterniond ecompass_nwu_from_f(const Eigen::Vector3d& accel_in_f,
                                       const Eigen::Vector3d& mag_in_f) {
  if (!accel_in_f.allFinite() || !mag_in_f.allFinite() || accel_in_f.norm() == 0.0 ||
      mag_in_f.norm() == 0.0)
    throw std::invalid_argument("ecompass: accel and mag must be finite and non-zero");
  const Eigen::Vector3d up = accel_in_f.normalized();
  const Eigen::Vector3d west_unnormalised = up.cross(mag_in_f);
  if (west_unnormalised.norm() <= 1e-9 * mag_in_f.norm())
    throw std::invalid_argument("ecompass: accel and mag are parallel, heading undefined");
  const Eigen::Vector3d west = west_unnormalised.normalized();
  const Eigen::Vector3d north = west.cross(up);
  Eigen::Matrix3d nwu_from_f;
  nwu_from_f.row(0) = north.transpose();
  nwu_from_f.row(1) = west.transpose();
  nwu_from_f.row(2) = up.transpose();
  Eigen::Quaterniond q(nwu_from_f);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  return q;
}

EcompassResult ecompass_init(std::span<const Eigen::Vector3d> accel_in_f,
                             std::span<const Eigen::Vector3d> gyro_in_f_rads,
                             std::span<const Eigen::Vector3d> mag_in_f,
                             const EcompassParams& params) {
  if (const auto reasons = params.validate(); !reasons.empty())
    throw std::invalid_argument(reasons.front());
  const std::size_t n = std::min({accel_in_f.size(), gyro_in_f_rads.size(), mag_in_f.size()});
  if (n == 0) throw std::runtime_error("ecompass init: no samples in the static window");
  EcompassResult r;
  r.samples_used = n;
  double norm_sum = 0.0, norm_sq_sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    r.mean_accel_in_f += accel_in_f[k];
    r.mean_mag_in_f += mag_in_f[k];
    r.max_gyro_rads = std::max(r.max_gyro_rads, gyro_in_f_rads[k].norm());
    const double an = accel_in_f[k].norm();
    norm_sum += an;
    norm_sq_sum += an * an;
  }
  const double dn = static_cast<double>(n);
  r.mean_accel_in_f /= dn;
  r.mean_mag_in_f /= dn;
  const double norm_mean = norm_sum / dn;
  const double norm_var = std::max(0.0, norm_sq_sum / dn - norm_mean * norm_mean);
  r.accel_norm_rel_std = norm_mean > 0.0 ? std::sqrt(norm_var) / norm_mean : 0.0;
  const double an = r.mean_accel_in_f.norm(), mn = r.mean_mag_in_f.norm();
  if (an == 0.0 || mn == 0.0)
    throw std::runtime_error("ecompass init: mean accel or mean mag over the window is zero");
  r.accel_mag_angle_deg =
      std::acos(std::clamp(r.mean_accel_in_f.dot(r.mean_mag_in_f) / (an * mn), -1.0, 1.0)) /
      imu::rad_per_deg;

  if (r.max_gyro_rads > params.max_gyro_rads)
    throw std::runtime_error(fmt::format(
        "ecompass init: not static in the first {} s: max |gyro| = {:.4f} rad/s > {:.4f} rad/s "
        "(use --init identity, or start the log at rest)",
        params.window_s, r.max_gyro_rads, params.max_gyro_rads));
  if (r.accel_norm_rel_std > params.max_accel_norm_rel_std)
    throw std::runtime_error(fmt::format(
        "ecompass init: not static in the first {} s: std(|accel|)/mean = {:.4f} > {:.4f}",
        params.window_s, r.accel_norm_rel_std, params.max_accel_norm_rel_std));
  const double angle_from_parallel = std::min(r.accel_mag_angle_deg, 180.0 - r.accel_mag_angle_deg);
  if (angle_from_parallel < params.min_accel_mag_angle_deg)
    throw std::runtime_error(fmt::format(
        "ecompass init: accel and mag are {:.2f} deg from parallel (< {:.2f} deg): heading "
        "undefined",
        angle_from_parallel, params.min_accel_mag_angle_deg));
  r.nwu_from_f = ecompass_nwu_from_f(r.mean_accel_in_f, r.mean_mag_in_f);
  return r;
}

}  // namespace bbx::fusion
