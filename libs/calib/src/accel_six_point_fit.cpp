// Six-point accelerometer calibration, thesis 2.12, thesis 2.13 (and Appendix A,
// calib_accel_6_points), plus the pose picking used when the six readings come from a capture.
#include <bbx/calib/accel_fit.hpp>

#include <cmath>
#include <stdexcept>

namespace bbx::calib {

namespace {
constexpr double mg_per_mps2 = 1000.0 / imu::standard_gravity_mps2;
constexpr double deg_per_rad = 1.0 / imu::rad_per_deg;
}  // namespace

std::vector<std::string> AccelFitParams::validate() const {
  std::vector<std::string> errors;
  if (!(gravity_mps2 > 0.0)) errors.emplace_back("gravity_mps2 must be > 0");
  if (model != "auto" && model != "axis" && model != "misalignment") {
    errors.emplace_back("model must be auto, axis or misalignment (got '" + model + "')");
  }
  if (min_poses_axis < 6) errors.emplace_back("min_poses_axis must be >= 6 (6 parameters)");
  if (min_poses_misalignment < 9) errors.emplace_back("min_poses_misalignment must be >= 9");
  if (!(distinct_pose_min_angle_deg > 0.0)) errors.emplace_back("distinct_pose_min_angle_deg <= 0");
  return errors;
}

SixPointTerms six_point_terms(const SixPointReadings& r) {
  SixPointTerms t;
  // thesis 2.12
  t.offset << (r.x_up.x() + r.x_down.x()) / 2.0, (r.y_up.y() + r.y_down.y()) / 2.0,
      (r.z_up.z() + r.z_down.z()) / 2.0;
  // thesis 2.13 (1/m_k)
  t.half_range << (r.x_up.x() - r.x_down.x()) / 2.0, (r.y_up.y() - r.y_down.y()) / 2.0,
      (r.z_up.z() - r.z_down.z()) / 2.0;
  return t;
}

NormError accel_norm_error(std::span<const Eigen::Vector3d> accel_mps2,
                           const Eigen::Vector3d& offset_mps2, const Eigen::Matrix3d& matrix,
                           double gravity_mps2) {
  NormError e;
  if (accel_mps2.empty()) return e;
  double ss = 0.0;
  for (const Eigen::Vector3d& a : accel_mps2) {
    const double d_mg = ((matrix * (a - offset_mps2)).norm() - gravity_mps2) * mg_per_mps2;
    ss += d_mg * d_mg;
    e.max_abs_mg = std::max(e.max_abs_mg, std::abs(d_mg));
  }
  e.rms_mg = std::sqrt(ss / static_cast<double>(accel_mps2.size()));
  return e;
}

AccelFitResult fit_accel_six_point(const SixPointReadings& readings_mps2,
                                   const AccelFitParams& params) {
  if (const auto errors = params.validate(); !errors.empty()) {
    throw std::invalid_argument("AccelFitParams: " + errors.front());
  }
  const SixPointTerms t = six_point_terms(readings_mps2);
  AccelFitResult r;
  r.offset_mps2 = t.offset;
  r.matrix = Eigen::Matrix3d::Zero();
  for (int k = 0; k < 3; ++k) r.matrix(k, k) = params.gravity_mps2 / t.half_range[k];
  r.report.method = "six_point";
  r.report.model = "axis";

  std::vector<Eigen::Vector3d> six{readings_mps2.x_up, readings_mps2.x_down,
                                   readings_mps2.y_up, readings_mps2.y_down,
                                   readings_mps2.z_up, readings_mps2.z_down};
  std::vector<Eigen::Vector3d> raw = six;
  if (!readings_mps2.cross_axes_known) {
    // Only the vertical component of each pose exists (the others are 0 in `raw`); for the
    // corrected figures the unknown components are taken as equal to their offsets.
    for (std::size_t i = 0; i < six.size(); ++i) {
      const auto axis = static_cast<Eigen::Index>(i / 2);
      const double v = six[i][axis];
      raw[i] = Eigen::Vector3d::Zero();
      raw[i][axis] = v;
      six[i] = t.offset;
      six[i][axis] = v;
    }
  }
  const NormError before =
      accel_norm_error(raw, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), params.gravity_mps2);
  const NormError after = accel_norm_error(six, r.offset_mps2, r.matrix, params.gravity_mps2);
  // thesis 2.13 assumes each axis exactly vertical: the largest tilt of a reading (offset removed)
  // from its nominal axis says how good that assumption was.
  double max_tilt_deg = 0.0;
  for (std::size_t i = 0; i < six.size(); ++i) {
    const Eigen::Vector3d d = six[i] - t.offset;
    const int axis = static_cast<int>(i / 2);
    const double c = std::abs(d[axis]) / std::max(d.norm(), 1e-12);
    max_tilt_deg = std::max(max_tilt_deg, std::acos(std::min(1.0, c)) * deg_per_rad);
  }
  auto& q = r.report.quality;
  q["norm_error_rms_before_mg"] = before.rms_mg;
  q["norm_error_max_before_mg"] = before.max_abs_mg;
  q["norm_error_rms_after_mg"] = after.rms_mg;
  q["norm_error_max_after_mg"] = after.max_abs_mg;
  q["pose_tilt_max_deg"] = max_tilt_deg;
  const double max_offset_mg = t.offset.cwiseAbs().maxCoeff() * mg_per_mps2;
  q["offset_max_mg"] = max_offset_mg;
  double max_scale_err = 0.0;
  bool positive = true;
  for (int k = 0; k < 3; ++k) {
    positive = positive && t.half_range[k] > 0.0;
    max_scale_err = std::max(max_scale_err, std::abs(r.matrix(k, k) - 1.0));
  }
  q["scale_error_max"] = max_scale_err;
  auto& g = r.report.gates;
  g.push_back(gate_true("accel.six_point.order", positive,
                        "an 'up' reading is not above its 'down' reading: the six positions "
                        "were taken in the wrong order or orientation"));
  g.push_back(gate_at_most("accel.offset", max_offset_mg, params.max_offset_mg, "mg",
                           "offset implausibly large: check the positions and the scale code"));
  g.push_back(gate_at_most("accel.scale", max_scale_err, params.max_scale_error, "",
                           "scale implausible: check the positions and the full-scale code"));
  if (readings_mps2.cross_axes_known) {
    g.push_back(gate_at_most("accel.six_point.tilt", max_tilt_deg, 10.0, "deg",
                             "a position was not vertical: repeat it against a square edge"));
  } else {
    q.erase("pose_tilt_max_deg");
    r.report.notes.emplace_back(
        "only the vertical axis of each pose is known: pose tilt not checked, the error figures "
        "use the vertical components alone (before: raw vs g; after: 0 by construction)");
  }
  return r;
}

std::optional<SixPointReadings> six_point_from_poses(
    std::span<const Eigen::Vector3d> pose_means_mps2) {
  const double min_cos = std::cos(25.0 * imu::rad_per_deg);
  std::array<std::optional<Eigen::Vector3d>, 6> best;
  std::array<double, 6> best_cos{};
  for (const Eigen::Vector3d& p : pose_means_mps2) {
    const double n = p.norm();
    if (!(n > 0.0)) continue;
    for (int axis = 0; axis < 3; ++axis) {
      for (int s = 0; s < 2; ++s) {
        const double c = (s == 0 ? 1.0 : -1.0) * p[axis] / n;
        const auto slot = static_cast<std::size_t>(2 * axis + s);
        if (c >= min_cos && c > best_cos[slot]) {
          best_cos[slot] = c;
          best[slot] = p;
        }
      }
    }
  }
  for (const auto& b : best) {
    if (!b) return std::nullopt;
  }
  return SixPointReadings{*best[0], *best[1], *best[2], *best[3], *best[4], *best[5]};
}

std::size_t count_distinct_poses(std::span<const Eigen::Vector3d> poses_mps2,
                                 double min_angle_deg) {
  const double max_cos = std::cos(min_angle_deg * imu::rad_per_deg);
  std::vector<Eigen::Vector3d> centres;
  for (const Eigen::Vector3d& p : poses_mps2) {
    if (!(p.norm() > 0.0)) continue;
    const Eigen::Vector3d u = p.normalized();
    bool found = false;
    for (const Eigen::Vector3d& c : centres) {
      if (u.dot(c) > max_cos) {
        found = true;
        break;
      }
    }
    if (!found) centres.push_back(u);
  }
  return centres.size();
}

}  // namespace bbx::calib
