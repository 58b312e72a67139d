// Measurement models at a node (docs/nav.md "Measurements"): GPS position / altitude / velocity,
// zero velocity and zero rate at rest, the non-holonomic constraint and magnetometer heading.
// Each builds r = z - h(x), its Jacobian H with respect to the error state, and R.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "prepared.hpp"

namespace bbx::nav::detail {
namespace {

constexpr double rad = std::numbers::pi / 180.0;

double wrap_pi(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

template <int M>
void count(Counts& c, Meas m, const UpdateResult& u) {
  (u.accepted ? c.accepted : c.rejected)[m] += 1;
  if (u.accepted) {
    c.nis[m] += u.mahalanobis2;
    c.dof[m] += M;
  }
}

// Azimuth of a body-frame vector v seen in NED (R v) and its Jacobian with respect to the local
// attitude error: R Exp(dtheta) v ~ R v - R [v]x dtheta, so H_theta = -grad(azimuth)(R v) R [v]x,
// grad = (-y, x, 0) / (x^2 + y^2). It keeps the tilt dependence of the azimuth.
struct Azimuth {
  double rad;
  Eigen::RowVector3d h_theta;
};
Azimuth azimuth_in_ned(const Mat3& R, const Vec3& v_body) {
  const Vec3 v = R * v_body;
  const double h2 = std::max(v.head<2>().squaredNorm(), 1e-12);
  const Eigen::RowVector3d grad(-v.y() / h2, v.x() / h2, 0.0);
  return {std::atan2(v.y(), v.x()), -grad * R * skew(v_body)};
}

// Mean of the block's gyro samples minus `bias_rads`.
Vec3 mean_rate(const Prepared& in, const BlockSummary& blk, const Vec3& bias_rads) {
  Vec3 w = Vec3::Zero();
  for (std::size_t i = blk.first; i <= blk.last; ++i) w += in.gyro[i];
  return w / static_cast<double>(blk.last - blk.first + 1) - bias_rads;
}

// An absolute heading has been measured (magnetometer or GPS course) since the start.
bool heading_observed(const Prepared& in, const Counts& c) {
  return in.x0_heading_carried_back || c.accepted[m_mag_heading] + c.accepted[m_course_align] > 0;
}

// Coarse heading alignment (NavParams::course_align_*): the GPS course as the vehicle heading
// until an absolute heading was measured or while its sigma is large, when the car rolls above
// the speed limit and turns slowly (course = heading but for side slip and the course noise).
bool course_align_update(const Prepared& in, const NavParams& prm, const BlockSummary& blk, double speed_mps,
                         double course_rad, Nominal& x, Cov& P, Counts& c, Cov& added_noise) {
  if (blk.pulse_hold || speed_mps < prm.course_align_min_speed_mps) return false;
  if (std::abs(mean_rate(in, blk, x.bg).z()) > prm.course_align_max_yaw_rate_rads) return false;  // slip grows in a turn
  const Mat3 R = x.q.toRotationMatrix();
  const Azimuth heading = azimuth_in_ned(R, Vec3::UnitX());  // the vehicle's heading
  Jacobian<1> H = Jacobian<1>::Zero();
  H.block<1, 3>(0, ia) = heading.h_theta;
  const double var = (H * P * H.transpose())(0, 0);
  if (heading_observed(in, c) && var <= std::pow(prm.course_align_heading_sigma_deg * rad, 2)) return false;
  // What was integrated with the unknown heading is forgotten first: the heading (a rotation about
  // the vertical), the velocity (up to the speed) and the position (what that velocity error
  // integrates to over a GPS correlation time) are given back their prior uncertainty, so that
  // the course and this epoch's GPS position and velocity set them (a coarse in-motion alignment,
  // Groves2013 sec. 14.2.3).
  // It is process noise of this node's prediction (added_noise): the smoother's P_k|k-1 must hold
  // it too, or its gain turns the reset into a confident tilt error (6 deg, sigma 0.07 deg).
  const Vec3 up_body = R.transpose().col(2);
  const double sh = prm.initial_heading_sigma_deg * rad;
  Cov added = Cov::Zero();
  added.block<3, 3>(ia, ia) = sh * sh * up_body * up_body.transpose();
  added.block<3, 3>(iv, iv) = Mat3::Identity() * speed_mps * speed_mps;
  added.block<3, 3>(ip, ip) = Mat3::Identity() * std::pow(speed_mps * prm.gps_error_correlation_s, 2);
  P += added;
  added_noise += added;
  const double s = std::hypot(prm.course_align_sigma_deg * rad, in.noise_sigma[m_gps_velocity_cross] / speed_mps);
  Eigen::Matrix<double, 1, 1> r(wrap_pi(course_rad - heading.rad));
  count<1>(c, m_course_align, kalman_update<1>(x, P, r, H, Eigen::Matrix<double, 1, 1>(s * s), 1e9));
  return true;
}

// Divergence reset (NavParams::gps_reset_rejections): what the GPS corrects gets back a wide
// uncertainty, as process noise of this node (added_noise: the smoother's P_k|k-1 holds it too).
// A filter that held the speed at zero through a smooth launch took the acceleration for tilt and
// accelerometer bias (a / g: 11 deg at 0.2 g), so those are opened as well as velocity and
// position; velocity and position by this epoch's innovations (GPS speed and course when there).
Cov divergence_reset_noise(const NavParams& prm, const GpsFix& f, const Nominal& x,
                           const Eigen::Vector2d& position_innovation_m) {
  double dv2 = std::pow(prm.initial_velocity_sigma_mps, 2);
  if (f.speed_mps && f.course_deg) {
    const double crs = *f.course_deg * rad;
    dv2 += (Eigen::Vector2d(std::cos(crs), std::sin(crs)) * *f.speed_mps - x.v.head<2>()).squaredNorm();
  }
  const double st = prm.gps_reset_tilt_sigma_deg * rad, sh = prm.initial_heading_sigma_deg * rad;
  const Vec3 up_body = x.q.conjugate() * Vec3::UnitZ();
  Cov added = Cov::Zero();
  added.block<3, 3>(ia, ia) = st * st * (Mat3::Identity() - up_body * up_body.transpose()) + sh * sh * up_body * up_body.transpose();
  added.block<3, 3>(iv, iv) = Mat3::Identity() * dv2;
  added.block<3, 3>(ip, ip) = Mat3::Identity() * position_innovation_m.squaredNorm();
  added.block<3, 3>(iba, iba) = Mat3::Identity() * std::pow(prm.initial_accel_bias_sigma_mps2, 2);
  return added;
}

// GPS epochs whose epoch time is in (t_prev, t_node]: the state is extrapolated back to the
// epoch with the node's velocity / acceleration (first order; the gap is < one block).
void gps_updates(const Prepared& in, const NavParams& prm, const BlockSummary& blk,
                 std::size_t& next, double t_node, Nominal& x, Cov& P, Counts& c, Cov& added_noise) {
  while (next < in.gps.size() && in.gps[next].t_epoch_s <= t_node) {
    const GpsEpoch& e = in.gps[next++];
    const GpsFix& f = e.fix;
    const bool quality = f.valid && e.ned_m && (!f.satellites || *f.satellites >= prm.gps_min_satellites) &&
                         (!f.hdop || *f.hdop <= prm.gps_max_hdop);
    if (!quality) {
      c.rejected[m_gps_invalid] += 1;
      continue;
    }
    c.accepted[m_gps_invalid] += 1;
    // The true fix instant is t_epoch + the state gps_time_offset (a random constant, docs/nav.md
    // "State"); each model below extrapolates from the node back to it, so d h / d offset = the
    // extrapolated quantity's rate (v for position, a for velocity).
    const auto epoch_gap = [&] { return t_node - e.t_epoch_s - x.gps_time_offset_s; };
    // An alignment epoch takes the GPS position and velocity ungated too: what was integrated
    // with the wrong heading would fail the gates from then on (and never recover).
    const bool aligned = f.speed_mps && f.course_deg &&
                         course_align_update(in, prm, blk, *f.speed_mps, *f.course_deg * rad, x, P, c, added_noise);
    double gate = aligned ? 1e9 : prm.gps_gate_chi2;
    bool reset = false;
    // With the Gauss-Markov receiver error in the state (gps_error_correlation_s > 0) only the
    // uncorrelated part is measurement noise; without it, the whole HDOP x UERE.
    const bool gm = prm.gps_error_correlation_s > 0.0;
    {  // horizontal position: h = p - v dt + gps_err
      const double dt = epoch_gap();
      const double sh = gm ? in.noise_sigma[m_gps_position]
                           : std::max(prm.gps_min_position_sigma_m, f.hdop.value_or(3.0) * prm.gps_uere_m);
      Jacobian<2> H = Jacobian<2>::Zero();
      H.block<2, 2>(0, ip) = Eigen::Matrix2d::Identity();
      H.block<2, 2>(0, iv) = -dt * Eigen::Matrix2d::Identity();
      H.block<2, 2>(0, igps) = Eigen::Matrix2d::Identity();
      H.block<2, 1>(0, itime) = x.v.head<2>();
      const Eigen::Vector2d r = e.ned_m->head<2>() - (x.p - x.v * dt + x.gps_err).head<2>();
      const Eigen::Matrix2d Rm = Eigen::Matrix2d::Identity() * sh * sh;
      UpdateResult u = kalman_update<2>(x, P, r, H, Rm, gate);
      c.gps_position_rejected_run = u.accepted ? 0 : c.gps_position_rejected_run + 1;
      if (prm.gps_reset_rejections > 0 && c.gps_position_rejected_run >= static_cast<std::size_t>(prm.gps_reset_rejections)) {
        const Cov added = divergence_reset_noise(prm, f, x, r);
        P += added;
        added_noise += added;
        gate = 1e9;  // this epoch's velocity too
        reset = true;
        u = kalman_update<2>(x, P, r, H, Rm, gate);  // x is unchanged by the rejected update
        c.gps_position_rejected_run = 0;
        if (c.accepted[m_gps_reset] == 0) c.gps_first_reset_t_s = e.t_epoch_s;
        c.gps_last_reset_t_s = e.t_epoch_s;
        c.accepted[m_gps_reset] += 1;
      }
      count<2>(c, m_gps_position, u);
    }
    {  // altitude (stored from an earlier epoch by firmware 1: gps_altitude_lag_s)
      const double dta = epoch_gap() + (f.epoch_coherent ? 0.0 : prm.gps_altitude_lag_s);
      const double sv = gm ? in.noise_sigma[m_gps_altitude]
                           : std::max(prm.gps_min_position_sigma_m, f.vdop.value_or(2.0 * f.hdop.value_or(3.0)) * prm.gps_uere_m);
      Jacobian<1> H = Jacobian<1>::Zero();
      H(0, ip + 2) = 1.0;
      H(0, iv + 2) = -dta;
      H(0, igps + 2) = 1.0;
      H(0, itime) = x.v.z();
      Eigen::Matrix<double, 1, 1> r(e.ned_m->z() - (x.p.z() - x.v.z() * dta + x.gps_err.z()));
      count<1>(c, m_gps_altitude, kalman_update<1>(x, P, r, H, Eigen::Matrix<double, 1, 1>(sv * sv), reset ? 1e9 : prm.gps_gate_chi2));
    }
    if (f.speed_mps && f.course_deg) {  // horizontal velocity from speed and course
      // Noise along the track (the speed's) and across it (speed x the course's), independent:
      // R = T diag(sa^2, sc^2) T', T = [along across]; both inflated below 1 m/s.
      const double s = *f.speed_mps, crs = *f.course_deg * rad;
      const auto inflate = [s](double sigma) { return std::max(sigma, s < 1.0 ? 1.0 - s + sigma : 0.0); };
      const double sa = inflate(in.noise_sigma[m_gps_velocity]), sc = inflate(in.noise_sigma[m_gps_velocity_cross]);
      Eigen::Matrix2d T;
      T << std::cos(crs), -std::sin(crs), std::sin(crs), std::cos(crs);
      const Eigen::Matrix2d R = T * Eigen::Vector2d(sa * sa, sc * sc).asDiagonal() * T.transpose();
      const double dt = epoch_gap();
      Jacobian<2> H = Jacobian<2>::Zero();
      H.block<2, 2>(0, iv) = Eigen::Matrix2d::Identity();
      H.block<2, 1>(0, itime) = blk.accel_ned_mps2.head<2>();
      const Eigen::Vector2d z(s * std::cos(crs), s * std::sin(crs));
      const Eigen::Vector2d r = z - (x.v - blk.accel_ned_mps2 * dt).head<2>();
      // Per-component consistency for the noise adaptation: r_k^2 / S_kk in the track frame.
      const Eigen::Matrix2d S_track = T.transpose() * (H * P * H.transpose() + R) * T;
      const Eigen::Vector2d r_track = T.transpose() * r;
      const UpdateResult u = kalman_update<2>(x, P, r, H, R, gate);
      for (const Meas m : {m_gps_velocity, m_gps_velocity_cross}) {
        const int k = m == m_gps_velocity ? 0 : 1;
        (u.accepted ? c.accepted : c.rejected)[m] += 1;
        if (!u.accepted) continue;
        c.nis[m] += r_track[k] * r_track[k] / S_track(k, k);
        c.dof[m] += 1;
      }
    }
  }
}

// Rest: every sample's bias-corrected rate small and |f| steady, no GPS fix near reporting motion.
bool detect_rest(const Prepared& in, const NavParams& prm, const BlockSummary& blk, const Nominal& x,
                 const Cov& P) {
  if (blk.pulse_hold) return false;
  const double speed_sigma = std::sqrt(std::max(0.0, P.block<3, 3>(iv, iv).trace()));
  if (x.v.norm() > std::max(prm.rest_max_speed_mps, 3.0 * speed_sigma)) return false;
  double sum = 0.0, sum2 = 0.0;
  Vec3 f_sum = Vec3::Zero();
  const double n = static_cast<double>(blk.last - blk.first + 1);
  for (std::size_t i = blk.first; i <= blk.last; ++i) {
    if (in.gps_moving[i] || (in.gyro[i] - x.bg).norm() > prm.rest_gyro_rads) return false;
    const Vec3 f = in.accel[i] - x.ba;
    const double a = f.norm();
    f_sum += f;
    sum += a;
    sum2 += a * a;
  }
  const double var = std::max(0.0, sum2 / n - (sum / n) * (sum / n));
  if (n < 2 || std::sqrt(var) > prm.rest_accel_std_mps2) return false;
  // At rest the specific force is gravity's reaction, vertical in NED. A steady acceleration
  // without rotation (a smooth launch or braking: |f| and the gyro cannot tell it from rest)
  // shows as a horizontal part. The allowance grows by g x 3 tilt sigmas: a tilt error puts
  // gravity into the horizontal too.
  const double tilt_sigma = std::sqrt(std::max(0.0, P(ia, ia) + P(ia + 1, ia + 1)));
  const double horizontal = (x.q * (f_sum / n)).head<2>().norm();
  return horizontal <= prm.rest_max_horizontal_accel_mps2 + 3.0 * in.earth.gravity_ned_mps2.z() * tilt_sigma;
}

void rest_updates(const Prepared& in, const NavParams& prm, const BlockSummary& blk, Nominal& x,
                  Cov& P, Counts& c) {
  {
    Jacobian<3> H = Jacobian<3>::Zero();
    H.block<3, 3>(0, iv) = Mat3::Identity();
    const Vec3 r = -x.v;
    const double s2 = prm.zupt_sigma_mps * prm.zupt_sigma_mps;
    count<3>(c, m_zupt, kalman_update<3>(x, P, r, H, Mat3::Identity() * s2, 1e9));
  }
  const Vec3 earth_body = x.q.toRotationMatrix().transpose() * in.earth.rate_ned_rads;
  Jacobian<3> H = Jacobian<3>::Zero();
  H.block<3, 3>(0, ibg) = Mat3::Identity();
  const Vec3 r = mean_rate(in, blk, x.bg) - earth_body;
  const double s2 = prm.zaru_sigma_rads * prm.zaru_sigma_rads;
  count<3>(c, m_zaru, kalman_update<3>(x, P, r, H, Mat3::Identity() * s2, 1e9));
}

// No lateral / vertical velocity in the body frame: v_b = R' v, H_theta = [v_b]x, H_v = R'.
void nhc_update(const Prepared& in, const NavParams& prm, const BlockSummary& blk, Nominal& x,
                Cov& P, Counts& c) {
  // Before any absolute heading the constraint would tie the velocity to an unknown heading, and
  // the GPS velocity that could correct it would then fail its gate.
  if (blk.pulse_hold || x.v.norm() < prm.nhc_min_speed_mps || !heading_observed(in, c)) return;
  Vec3 f = Vec3::Zero();
  for (std::size_t i = blk.first; i <= blk.last; ++i) f += in.accel[i] - x.ba;
  const double n = static_cast<double>(blk.last - blk.first + 1);
  if (std::abs(f.y() / n) > prm.nhc_max_lateral_accel_mps2 || std::abs(mean_rate(in, blk, x.bg).z()) > prm.nhc_max_yaw_rate_rads) {
    c.rejected[m_nhc] += 1;
    return;
  }
  const Mat3 rt = x.q.toRotationMatrix().transpose();
  const Vec3 vb = rt * x.v;
  const Mat3 h_theta = skew(vb);
  Jacobian<2> H = Jacobian<2>::Zero();
  H.block<2, 3>(0, ia) = h_theta.bottomRows<2>();
  H.block<2, 3>(0, iv) = rt.bottomRows<2>();
  const Eigen::Vector2d r = -vb.tail<2>();
  const double s2 = in.noise_sigma[m_nhc] * in.noise_sigma[m_nhc];
  count<2>(c, m_nhc, kalman_update<2>(x, P, r, H, Eigen::Matrix2d::Identity() * s2, 50.0));
}

// Tilt-compensated magnetometer heading (true north via the reference field's declination),
// gated on |m| and dip against the reference field. H: d(heading)/d(local attitude error).
void mag_update(const Prepared& in, const NavParams& prm, const BlockSummary& blk, Nominal& x,
                Cov& P, Counts& c) {
  if (!prm.use_magnetometer || !in.field_ned_uT || blk.pulse_hold) return;
  for (std::size_t i = blk.first; i <= blk.last; ++i) {
    if (in.mag_bad[i]) {
      c.rejected[m_mag_heading] += 1;
      return;
    }
  }
  const Vec3& m = blk.mag_body_uT;
  const Vec3& ref = *in.field_ned_uT;
  const Mat3 R = x.q.toRotationMatrix();
  const Vec3 m_ned = R * m;  // tilt compensation with the current attitude
  const double dip = std::atan2(m_ned.z(), m_ned.head<2>().norm());
  const double ref_dip = std::atan2(ref.z(), ref.head<2>().norm());
  if (std::abs(m.norm() / ref.norm() - 1.0) > prm.mag_field_tolerance ||
      std::abs(dip - ref_dip) > prm.mag_dip_tolerance_deg * rad) {
    c.rejected[m_mag_heading] += 1;
    return;
  }
  // Residual: azimuth of the reference horizontal field minus that of the measured field rotated
  // into NED (azimuth_in_ned: the tilt dependence of the tilt-compensated heading is in H too,
  // docs/nav.md).
  const Azimuth measured = azimuth_in_ned(R, m);
  // The true field's azimuth is the reference's plus the bias state: r = az_ref + b - az(R m),
  // H_b = -1 (docs/nav.md "State"). H_theta is taken at the predicted field R' Rz(b) ref, not at
  // the measured m: the measured one carries the noise that is in r too, and the pair biased the
  // tilt (errors in variables: a mean roll error of +0.47 deg over 16 hill climbs whose
  // magnetometer noise was the 3 deg per block the filter assumes).
  const double psi_err = wrap_pi(std::atan2(ref.y(), ref.x()) + x.mag_azimuth_bias_rad - measured.rad);
  const Vec3 predicted_body = R.transpose() * (Eigen::AngleAxisd(x.mag_azimuth_bias_rad, Vec3::UnitZ()) * ref);
  Jacobian<1> H = Jacobian<1>::Zero();
  H.block<1, 3>(0, ia) = azimuth_in_ned(R, predicted_body).h_theta;
  H(0, imag) = -1.0;
  const double s = in.noise_sigma[m_mag_heading];
  Eigen::Matrix<double, 1, 1> r(psi_err);
  count<1>(c, m_mag_heading, kalman_update<1>(x, P, r, H, Eigen::Matrix<double, 1, 1>(s * s), 16.0));
}

}  // namespace

bool update_node(const Prepared& in, const NavParams& prm, const BlockSummary& blk,
                 std::size_t& next_gps, double t_node, Nominal& x, Cov& P, Counts& c, Cov& added_noise) {
  gps_updates(in, prm, blk, next_gps, t_node, x, P, c, added_noise);
  const bool rest = detect_rest(in, prm, blk, x, P);
  if (rest) {
    rest_updates(in, prm, blk, x, P, c);
  } else {
    nhc_update(in, prm, blk, x, P, c);
  }
  mag_update(in, prm, blk, x, P, c);
  return rest;
}

}  // namespace bbx::nav::detail
