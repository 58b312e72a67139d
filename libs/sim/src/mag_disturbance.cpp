#include <bbx/sim/mag_disturbance.hpp>

#include <cmath>
#include <stdexcept>

namespace bbx::sim {

void add_mag_disturbance(SimResult& r, const MagDisturbance& d) {
  if (!std::isfinite(d.start_s) || !std::isfinite(d.duration_s) || d.duration_s < 0.0 ||
      !d.delta_ned_uT.allFinite())
    throw std::invalid_argument("mag disturbance: start, duration (>= 0) and field must be finite");
  // AK8963 axes from MPU axes (docs/conventions.md "Sensor frames"): x_mag = y_mpu,
  // y_mag = x_mpu, z_mag = -z_mpu.
  Eigen::Matrix3d mag_from_mpu;
  mag_from_mpu << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  const Eigen::Matrix3d& soft_iron = r.errors.mag.soft_iron;
  for (std::size_t k = 0; k < r.samples.size() && k < r.truth.size(); ++k) {
    const double t = r.samples[k].t_s;
    if (t < d.start_s || t >= d.start_s + d.duration_s) continue;
    const Eigen::Vector3d delta_mag =
        mag_from_mpu * (r.truth[k].ned_from_mpu.conjugate() * d.delta_ned_uT);
    r.truth[k].mag_in_mag_uT += delta_mag;
    r.samples[k].mag_uT += soft_iron * delta_mag;
  }
}

}  // namespace bbx::sim
