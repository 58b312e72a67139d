#include <bbx/fusion/remap.hpp>

#include <cmath>

#include <Eigen/LU>
#include <fmt/format.h>

namespace bbx::fusion {

Eigen::Matrix3d mpu_from_mag() {
  Eigen::Matrix3d m;
  m << 0, 1, 0,  //
      1, 0, 0,   //
      0, 0, -1;
  return m;
}

Alignment Alignment::seed() {
  // Thesis 4.3.1: negate x and y of accel and gyro (180 deg about z_mpu).
  return from_f_from_mpu(Eigen::Vector3d(-1.0, -1.0, 1.0).asDiagonal());
}

Alignment Alignment::none() { return Alignment{}; }

Alignment Alignment::from_f_from_mpu(const Eigen::Matrix3d& f_from_mpu) {
  return Alignment{f_from_mpu, f_from_mpu * mpu_from_mag()};
}

std::vector<std::string> Alignment::validate() const {
  std::vector<std::string> reasons;
  const auto check = [&reasons](const Eigen::Matrix3d& m, const char* name) {
    if (!m.allFinite()) {
      reasons.push_back(fmt::format("{} has non-finite elements", name));
      return;
    }
    const double ortho_error = (m.transpose() * m - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (ortho_error > 1e-6)
      reasons.push_back(fmt::format("{} is not orthonormal (max |M^T M - I| = {:.3g})", name, ortho_error));
    else if (m.determinant() < 0.0)
      reasons.push_back(fmt::format("{} is a reflection (det = -1): F would be left-handed", name));
  };
  check(f_from_mpu, "f_from_mpu");
  check(f_from_mag, "f_from_mag");
  return reasons;
}

}  // namespace bbx::fusion
