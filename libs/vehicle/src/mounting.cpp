// estimate_mounting (down from rest, forward from GPS: rest_down.cpp, gps_forward.cpp), the
// overrides (identity, seed, user matrix, mounting file) and the parameter checks.
#include <bbx/vehicle/mounting.hpp>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "estimate_parts.hpp"

namespace bbx::vehicle {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

void check(std::vector<std::string>& out, bool ok, std::string_view name, std::string_view rule) {
  if (!ok) out.push_back(fmt::format("{} must be {}", name, rule));
}
}  // namespace

std::vector<std::string> MountingParams::validate() const {
  std::vector<std::string> e;
  check(e, rest_window_s >= 0.2 && rest_window_s <= 10.0, "rest_window_s", "in [0.2, 10]");
  check(e, rest_gyro_std_max_rads > 0.0, "rest_gyro_std_max_rads", "> 0");
  check(e, rest_accel_std_max_mps2 > 0.0, "rest_accel_std_max_mps2", "> 0");
  check(e, rest_norm_tolerance_mps2 > 0.0, "rest_norm_tolerance_mps2", "> 0");
  check(e, rest_speed_max_mps >= 0.0, "rest_speed_max_mps", ">= 0");
  check(e, rest_cluster_deg > 0.0 && rest_cluster_deg <= 90.0, "rest_cluster_deg", "in (0, 90]");
  check(e, gravity_mps2 > 9.7 && gravity_mps2 < 9.9, "gravity_mps2", "in (9.7, 9.9)");
  check(e, gps_max_gap_s > 0.0, "gps_max_gap_s", "> 0");
  check(e, exclude_accel_g > 1.0, "exclude_accel_g", "> 1");
  check(e, post_crash_skip_s >= 0.0, "post_crash_skip_s", ">= 0");
  check(e, exclude_rate_dps > 0.0, "exclude_rate_dps", "> 0");
  check(e, min_excitation_mps2sq > 0.0, "min_excitation_mps2sq", "> 0");
  check(e, level_road_sigma_deg >= 0.0, "level_road_sigma_deg", ">= 0");
  check(e, accel_offset_sigma_mps2 >= 0.0, "accel_offset_sigma_mps2", ">= 0");
  check(e, max_uncertainty_deg > 0.0, "max_uncertainty_deg", "> 0");
  return e;
}

std::string_view to_string(MountingMethod m) {
  switch (m) {
    case MountingMethod::estimated: return "estimated from the dump (rest gravity + GPS speed change)";
    case MountingMethod::identity: return "identity (given)";
    case MountingMethod::seed: return "seed: thesis box diag(-1, 1, -1) (given)";
    case MountingMethod::user: return "user file (given)";
  }
  return "?";
}

Mounting estimate_mounting(std::span<const imu::ImuSample> samples,
                           std::span<const parse::GpsRecord> gps, const MountingParams& p) {
  if (const auto e = p.validate(); !e.empty()) throw std::invalid_argument(e.front());
  Mounting m;
  m.method = MountingMethod::estimated;
  const detail::GpsSpeed speed(gps, p);
  const auto down = detail::estimate_down(samples, speed, p, m.evidence);
  if (!down) {
    m.problems.emplace_back("no rest window found: down (vehicle z) cannot be estimated");
    return m;
  }
  const auto fwd = detail::estimate_forward(samples, speed, down->down_mpu, p, m.evidence);
  m.tilt_uncertainty_deg = std::sqrt(down->sigma_deg * down->sigma_deg +
                                     p.level_road_sigma_deg * p.level_road_sigma_deg +
                                     std::pow(std::atan(p.accel_offset_sigma_mps2 / p.gravity_mps2) / kDeg, 2));
  if (!fwd) {
    m.problems.push_back(fmt::format(
        "not enough GPS speed change for the forward axis ({} intervals, excitation {:.2f} (m/s^2)^2, "
        "need {:.2f})", m.evidence.gps_intervals, m.evidence.excitation_mps2sq, p.min_excitation_mps2sq));
    return m;
  }
  const Eigen::Vector3d z = down->down_mpu;
  const Eigen::Vector3d x = fwd->forward_mpu;
  const Eigen::Vector3d y = z.cross(x);
  m.body_from_mpu.row(0) = x.transpose();
  m.body_from_mpu.row(1) = y.transpose();
  m.body_from_mpu.row(2) = z.transpose();
  m.heading_uncertainty_deg = fwd->sigma_deg;
  m.uncertainty_deg = std::hypot(m.tilt_uncertainty_deg, m.heading_uncertainty_deg);
  m.valid = true;
  if (std::abs(m.evidence.accel_scale - 1.0) > 0.25) {
    m.valid = false;
    m.problems.push_back(fmt::format("forward fit scale {:.2f} (expected 1): accelerometer and GPS "
                                     "speed do not agree", m.evidence.accel_scale));
  }
  if (m.uncertainty_deg > p.max_uncertainty_deg) {
    m.valid = false;
    m.problems.push_back(fmt::format("uncertainty {:.2f} deg above max_uncertainty_deg {:.2f}",
                                     m.uncertainty_deg, p.max_uncertainty_deg));
  }
  if (m.evidence.rest_windows_rejected > 0) {
    m.problems.push_back(fmt::format("{} rest window(s) disagree with the majority by more than "
                                     "{:.1f} deg (e.g. the car at rest on its side): not used",
                                     m.evidence.rest_windows_rejected, p.rest_cluster_deg));
  }
  return m;
}

Mounting identity_mounting() {
  Mounting m;
  m.method = MountingMethod::identity;
  m.valid = true;
  return m;
}

Mounting seed_mounting() {
  Mounting m;
  m.body_from_mpu = Eigen::Vector3d(-1.0, 1.0, -1.0).asDiagonal();
  m.method = MountingMethod::seed;
  m.valid = true;
  return m;
}

Mounting user_mounting(const Eigen::Matrix3d& r, double uncertainty_deg) {
  Mounting m;
  m.method = MountingMethod::user;
  m.uncertainty_deg = uncertainty_deg;
  const double orth = (r * r.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!r.allFinite() || orth > 1e-3 || r.determinant() < 0.0 || !(uncertainty_deg >= 0.0)) {
    m.problems.push_back(fmt::format("body_from_mpu is not a rotation (max |R R^T - I| = {:.2g}, "
                                     "det = {:.4f}) or uncertainty_deg < 0", orth, r.determinant()));
    return m;
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
  m.body_from_mpu = svd.matrixU() * svd.matrixV().transpose();
  m.valid = true;
  return m;
}

Mounting mounting_from_json(std::string_view text) {
  Mounting bad;
  bad.method = MountingMethod::user;
  try {
    nlohmann::json j = nlohmann::json::parse(text);
    if (j.contains("mounting")) j = j.at("mounting");
    const auto& rows = j.at("body_from_mpu");
    if (!rows.is_array() || rows.size() != 3) throw std::runtime_error("body_from_mpu must be [3][3]");
    Eigen::Matrix3d r;
    for (Eigen::Index i = 0; i < 3; ++i) {
      const auto& row = rows.at(static_cast<std::size_t>(i));
      if (!row.is_array() || row.size() != 3) throw std::runtime_error("body_from_mpu must be [3][3]");
      for (Eigen::Index k = 0; k < 3; ++k) r(i, k) = row.at(static_cast<std::size_t>(k)).get<double>();
    }
    const double u = j.contains("uncertainty_deg") ? j.at("uncertainty_deg").get<double>() : 0.0;
    return user_mounting(r, u);
  } catch (const std::exception& e) {
    bad.problems.push_back(fmt::format("mounting file: {}", e.what()));
    return bad;
  }
}

bool mounting_option_is_file(std::string_view option) {
  return !option.empty() && option != "estimate" && option != "identity" && option != "seed";
}

Mounting mounting_for_option(std::string_view option, std::span<const imu::ImuSample> samples,
                             std::span<const parse::GpsRecord> gps, std::string_view file_text) {
  if (option.empty() || option == "estimate") return estimate_mounting(samples, gps);
  if (option == "identity") return identity_mounting();
  if (option == "seed") return seed_mounting();
  return mounting_from_json(file_text);
}

double rotation_angle_deg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const double c = std::clamp((( a.transpose() * b).trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c) / kDeg;
}

}  // namespace bbx::vehicle
