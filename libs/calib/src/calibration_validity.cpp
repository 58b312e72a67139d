#include <bbx/calib/calibration_validity.hpp>

#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <fmt/format.h>

#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>

namespace bbx::calib {

namespace {

// Largest full scales of the MPU-9250 (+-16 g, +-2000 dps) and the AK8963 (+-4912 uT), product
// specification / datasheet: an offset or bias beyond them could never have been measured.
constexpr double max_accel_offset_mps2 = 16.0 * imu::standard_gravity_mps2;
constexpr double max_gyro_bias_rads = 2000.0 * imu::rad_per_deg;
constexpr double max_mag_uT = 4912.0;
// A scale factor outside [1/2, 2] is not a sensor error but a wrong unit or a broken file; the
// fit gates refuse 10 % (AccelFitParams::max_scale_error).
constexpr double min_gain = 0.5;
constexpr double max_gain = 2.0;

// det > 0 (no reflection, not singular) and a positive definite symmetric part (every axis
// keeps its sign) hold for every model; `gain_bounds` also bounds the singular values.
void check_matrix(const Eigen::Matrix3d& m, const std::string& field, bool gain_bounds,
                  std::vector<ValidityProblem>& out) {
  if (!m.allFinite()) {
    out.push_back({field, "not finite"});
    return;
  }
  const double det = m.determinant();
  if (!(det > 0.0)) {
    out.push_back({field, fmt::format("determinant {:.6g} <= 0 (singular or a reflection)", det)});
    return;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(0.5 * (m + m.transpose()));
  if (es.eigenvalues().minCoeff() <= 0.0)
    out.push_back({field, fmt::format("not positive definite (eigenvalue {:.6g})",
                                      es.eigenvalues().minCoeff())});
  if (!gain_bounds) return;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m);
  const auto s = svd.singularValues();
  if (s.minCoeff() < min_gain || s.maxCoeff() > max_gain)
    out.push_back({field, fmt::format("gains {:.6g}..{:.6g} outside [{}, {}]", s.minCoeff(),
                                      s.maxCoeff(), min_gain, max_gain)});
}

void check_vector(const Eigen::Vector3d& v, double limit, const std::string& field,
                  const char* unit, std::vector<ValidityProblem>& out) {
  if (!v.allFinite()) {
    out.push_back({field, "not finite"});
  } else if (v.cwiseAbs().maxCoeff() > limit) {
    out.push_back({field, fmt::format("|{:.6g}| {} exceeds the physical limit {:.6g} {}",
                                      v.cwiseAbs().maxCoeff(), unit, limit, unit)});
  }
}

}  // namespace

std::vector<ValidityProblem> validity_problems(const Calibration& c) {
  std::vector<ValidityProblem> out;
  if (c.gyro.calibrated) check_vector(c.gyro.bias_rads, max_gyro_bias_rads, "/gyro/bias_rads", "rad/s", out);
  if (c.accel.calibrated) {
    check_vector(c.accel.offset_mps2, max_accel_offset_mps2, "/accel/offset_mps2", "m/s^2", out);
    check_matrix(c.accel.matrix, "/accel/matrix", true, out);
  }
  if (c.mag.calibrated) {
    check_vector(c.mag.hard_iron_uT, max_mag_uT, "/mag/hard_iron_uT", "uT", out);
    // The soft-iron scale is free (some methods normalise to the field, some to 1).
    check_matrix(c.mag.soft_iron, "/mag/soft_iron", false, out);
    if (c.mag.field_uT && !(*c.mag.field_uT > 0.0 && *c.mag.field_uT <= max_mag_uT))
      out.push_back({"/mag/field_uT", fmt::format("{:.6g} uT outside (0, {}]", *c.mag.field_uT, max_mag_uT)});
  }
  return out;
}

}  // namespace bbx::calib
