#include <bbx/calib/drift_check.hpp>

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>

namespace bbx::calib {

namespace {
struct Si {
  Eigen::Vector3d accel_g;
  Eigen::Vector3d gyro_dps;
};
Si to_si(const StaticAverages& a) {
  const auto lg = imu::accel_lsb_per_g(a.accel_fs_code);
  const auto ld = imu::gyro_lsb_per_dps(a.gyro_fs_code);
  if (!lg || !ld) throw std::invalid_argument("drift check: bad full-scale code");
  return {a.accel_raw / *lg, a.gyro_raw / *ld};
}
}  // namespace

DriftResult check_drift(const StaticAverages& factory, const StaticAverages& power_on,
                        const DriftParams& p) {
  const Si f = to_si(factory);
  const Si o = to_si(power_on);
  DriftResult r;
  r.gyro_change_dps = o.gyro_dps - f.gyro_dps;
  r.accel_change_mg = (o.accel_g - f.accel_g) * 1000.0;
  r.accel_norm_change_mg = (o.accel_g.norm() - f.accel_g.norm()) * 1000.0;
  const double c = f.accel_g.normalized().dot(o.accel_g.normalized());
  r.pose_angle_deg = std::acos(std::clamp(c, -1.0, 1.0)) / imu::rad_per_deg;
  const char* axes[] = {"gx", "gy", "gz"};
  for (int k = 0; k < 3; ++k) {
    if (std::abs(r.gyro_change_dps[k]) > p.max_gyro_change_dps) {
      r.gyro_ok = false;
      r.reasons.push_back(fmt::format("{} bias moved {:+.3f} dps (limit {:.3f} dps)", axes[k],
                                      r.gyro_change_dps[k], p.max_gyro_change_dps));
    }
  }
  if (std::abs(r.accel_norm_change_mg) > p.max_accel_norm_change_mg) {
    r.accel_ok = false;
    r.reasons.push_back(fmt::format("|a| at rest moved {:+.1f} mg (limit {:.1f} mg)",
                                    r.accel_norm_change_mg, p.max_accel_norm_change_mg));
  }
  if (r.pose_angle_deg > p.pose_change_deg) {
    r.reasons.push_back(fmt::format(
        "pose differs by {:.1f} deg from the factory pose: per-axis accel changes are not offsets",
        r.pose_angle_deg));
  }
  r.recalibration_needed = !r.gyro_ok || !r.accel_ok;
  return r;
}

}  // namespace bbx::calib
