// Initial state (docs/nav.md "Initialisation"): tilt from the mean specific force over the first
// init_window_s, heading from the tilt-compensated magnetometer (or the first GPS course when
// moving), velocity from the first GPS epoch, position at the origin.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "setup.hpp"

namespace bbx::nav::detail {
namespace {
constexpr double rad = std::numbers::pi / 180.0;

Eigen::Quaterniond from_euler(double roll, double pitch, double heading) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(heading, Vec3::UnitZ()) *
                            Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
                            Eigen::AngleAxisd(roll, Vec3::UnitX()));
}
}  // namespace

void initial_state(Setup& s, const NavParams& prm) {
  Prepared& p = s.prepared;
  const double t0 = p.t_s.front();
  Vec3 f = Vec3::Zero(), m = Vec3::Zero();
  std::size_t n = 0;
  for (std::size_t i = 0; i < p.t_s.size() && p.t_s[i] - t0 <= prm.init_window_s; ++i, ++n) {
    f += p.accel[i];
    m += p.mag[i];
  }
  f /= static_cast<double>(n);
  m /= static_cast<double>(n);
  // At rest f_body = R' (0, 0, -g): pitch = atan2(f_x, |f_yz|), roll = atan2(-f_y, -f_z).
  const double pitch = std::atan2(f.x(), std::hypot(f.y(), f.z()));
  const double roll = std::atan2(-f.y(), -f.z());
  double heading = 0.0;
  double heading_sigma = prm.initial_heading_sigma_deg * rad;

  // First usable GPS epoch near the start.
  const GpsEpoch* g0 = nullptr;
  for (const auto& e : p.gps)
    if (e.fix.valid && e.ned_m && e.t_epoch_s >= t0 - 0.5) { g0 = &e; break; }
  const bool moving_gps = g0 && g0->t_epoch_s - t0 < 2.0 && g0->fix.speed_mps && *g0->fix.speed_mps > 3.0 && g0->fix.course_deg;

  const Eigen::Quaterniond level = from_euler(roll, pitch, 0.0);
  bool mag_ok = false;
  if (prm.use_magnetometer && p.field_ned_uT) {
    const Vec3 ml = level * m;  // horizontal frame aligned with the body heading
    const Vec3& ref = *p.field_ned_uT;
    mag_ok = std::abs(m.norm() / ref.norm() - 1.0) <= prm.mag_field_tolerance;
    if (mag_ok) heading = std::atan2(ref.y(), ref.x()) - std::atan2(ml.y(), ml.x());
  }
  if (!mag_ok && moving_gps) {
    heading = *g0->fix.course_deg * rad;
    heading_sigma = std::max(heading_sigma, 10.0 * rad);
  } else if (!mag_ok) {
    heading_sigma = std::max(heading_sigma, 60.0 * rad);
    s.warnings.push_back(std::string(kUnknownInitialHeading));
  }
  p.x0.q = from_euler(roll, pitch, std::remainder(heading, 2.0 * std::numbers::pi));
  p.x0_heading_from_magnetometer = mag_ok;

  double sv = prm.initial_velocity_sigma_mps;
  if (g0 && g0->t_epoch_s - t0 < 2.0 && g0->fix.speed_mps && g0->fix.course_deg) {
    const double spd = *g0->fix.speed_mps, c = *g0->fix.course_deg * rad;
    p.x0.v = Vec3(spd * std::cos(c), spd * std::sin(c), 0.0);
    sv = std::max(sv, 0.5 + 2.0 * std::abs(g0->t_epoch_s - t0));
    p.x0.p = *g0->ned_m - p.x0.v * (g0->t_epoch_s - t0);
  } else {
    sv = std::max(sv, 5.0);
    if (g0) p.x0.p = *g0->ned_m;
  }
  const double sp = g0 ? 5.0 + sv * std::abs(g0->t_epoch_s - t0) : 100.0;

  p.x0_heading_sigma_rad = heading_sigma;
  p.p0 = Cov::Zero();
  // The accelerometer tilt assumes a zero accel bias: its error is correlated with the bias error,
  // dtheta = -[g_b]x dba / g^2 (from f = -R' g + b_a), plus an uncorrelated part (motion, noise).
  const Vec3 g_b = p.x0.q.conjugate() * p.earth.gravity_ned_mps2;
  const Mat3 J = -skew(g_b) / g_b.squaredNorm();
  const Mat3 Pba = Mat3::Identity() * std::pow(prm.initial_accel_bias_sigma_mps2, 2);
  const double st = prm.initial_tilt_sigma_deg * rad;
  p.p0.block<3, 3>(ia, ia) = J * Pba * J.transpose();
  p.p0.block<3, 3>(ia, ia) += Vec3(st * st, st * st, heading_sigma * heading_sigma).asDiagonal().toDenseMatrix();
  p.p0.block<3, 3>(ia, iba) = J * Pba;
  p.p0.block<3, 3>(iba, ia) = (J * Pba).transpose();
  p.p0.block<3, 3>(iv, iv) = Mat3::Identity() * sv * sv;
  p.p0.block<3, 3>(ip, ip) = Mat3::Identity() * sp * sp;
  p.p0.block<3, 3>(ibg, ibg) = Mat3::Identity() * std::pow(prm.initial_gyro_bias_sigma_rads, 2);
  p.p0.block<3, 3>(iba, iba) = Pba;
  p.p0.block<3, 3>(ikz, ikz) = Mat3::Identity() * std::pow(prm.gyro_scale_uncertainty, 2);
  p.p0(imag, imag) = std::pow(prm.declination_sigma_deg * rad, 2);
  p.p0(itime, itime) = std::pow(prm.gps_time_offset_sigma_s, 2);
  p.p0.block<3, 3>(igps, igps) =
      Vec3(p.gps_error_sigma_h_m, p.gps_error_sigma_h_m, p.gps_error_sigma_v_m).cwiseAbs2().asDiagonal().toDenseMatrix();
}

}  // namespace bbx::nav::detail
