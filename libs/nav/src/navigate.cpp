// navigate(): setup, forward filter, smoother, and the per-sample outputs with their sigmas.
#include <bbx/nav/navigate.hpp>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "setup.hpp"

namespace bbx::nav {
namespace {

using namespace detail;
constexpr double deg = 180.0 / std::numbers::pi;

NavSample make_sample(const Setup& s, std::size_t i, const Nominal& x, const OutputCov& P, bool rest) {
  const Prepared& p = s.prepared;
  NavSample o;
  o.index = p.index[i];
  o.t_s = p.t_s[i];
  o.ned_from_body = x.q;
  const Mat3 R = x.q.toRotationMatrix();
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double pitch = -std::asin(std::clamp(R(2, 0), -1.0, 1.0));
  double heading = std::atan2(R(1, 0), R(0, 0)) * deg;
  if (heading < 0.0) heading += 360.0;
  o.roll_deg = roll * deg;
  o.pitch_deg = pitch * deg;
  o.heading_deg = heading;
  o.velocity_ned_mps = x.v;
  o.position_ned_m = x.p;
  if (s.frame) {
    const Vec3 g = s.frame->geodetic(x.p);
    o.lat_deg = g.x();
    o.lon_deg = g.y();
    o.alt_m = g.z();
  }
  o.attitude_cov_rad2 = P.attitude;
  // Euler-rate matrix maps the local (body) attitude error to (roll, pitch, heading) errors.
  const double cp = std::max(std::cos(pitch), 1e-6);
  Mat3 J;
  J << 1.0, std::sin(roll) * std::tan(pitch), std::cos(roll) * std::tan(pitch),
       0.0, std::cos(roll), -std::sin(roll),
       0.0, std::sin(roll) / cp, std::cos(roll) / cp;
  const Mat3 E = J * o.attitude_cov_rad2 * J.transpose();
  o.roll_sigma_deg = std::sqrt(std::max(0.0, E(0, 0))) * deg;
  o.pitch_sigma_deg = std::sqrt(std::max(0.0, E(1, 1))) * deg;
  o.heading_sigma_deg = std::sqrt(std::max(0.0, E(2, 2))) * deg;
  const Mat3& Pv = P.velocity;
  const double spd = x.v.norm();
  o.speed_sigma_mps = spd > 0.1 ? std::sqrt(std::max(0.0, (x.v / spd).dot(Pv * (x.v / spd))))
                                : std::sqrt(std::max(0.0, Pv.trace()));
  o.horizontal_position_sigma_m = std::sqrt(std::max(0.0, P.horizontal_position));
  o.gyro_bias_body_rads = x.bg;
  o.accel_bias_body_mps2 = x.ba;
  for (int k = 0; k < 3; ++k) {
    o.gyro_bias_sigma_rads[k] = std::sqrt(std::max(0.0, P.gyro_bias[k]));
    o.accel_bias_sigma_mps2[k] = std::sqrt(std::max(0.0, P.accel_bias[k]));
  }
  o.rate_body_rads = corrected_rate(x, p.gyro[i]) - R.transpose() * p.earth.rate_ned_rads;
  o.specific_force_body_mps2 = p.accel[i] - x.ba;
  o.clipped = p.clipped[i] != 0;
  o.at_rest = rest;
  return o;
}

}  // namespace

NavResult navigate(const NavInput& input, const NavParams& params) {
  if (const auto errors = params.validate(); !errors.empty())
    throw std::invalid_argument("navigate: invalid parameters: " + errors.front());
  Setup s = prepare(input, params);
  carry_back_course_heading(s, params);
  NoiseAdaptation adaptation;
  const ForwardRun fwd = adapt_measurement_noise(s.prepared, params, adaptation);
  const SmoothedRun sm = run_smoother(s.prepared, params, fwd);

  NavResult r;
  const std::size_t n = s.prepared.t_s.size(), nodes = fwd.nodes.size();
  if (params.forward_samples) r.forward.reserve(n);
  r.smoothed.reserve(n);
  // The filter's node covariances are unpacked once per block (forward samples only).
  OutputCov pf_prev;
  if (params.forward_samples) pf_prev = OutputCov::of(fwd.nodes[0].p_filt.unpack());
  if (params.forward_samples) r.forward.push_back(make_sample(s, 0, fwd.nodes[0].filtered, pf_prev, fwd.nodes[0].rest));
  r.smoothed.push_back(make_sample(s, 0, sm.nodes[0], sm.cov[0], fwd.nodes[0].rest));
  std::vector<Nominal> states;
  states.reserve(static_cast<std::size_t>(params.block_samples));
  for (std::size_t k = 1; k < nodes; ++k) {
    const std::size_t a = fwd.nodes[k - 1].sample, b = fwd.nodes[k].sample;
    if (params.forward_samples) {
      const OutputCov pf = OutputCov::of(fwd.nodes[k].p_filt.unpack());
      // The filter's covariance is the previous node's until the update at this node.
      forward_block_states(s.prepared, fwd, k, states);
      for (std::size_t i = a + 1; i <= b; ++i)
        r.forward.push_back(make_sample(s, i, states[i - a - 1], i == b ? pf : pf_prev, fwd.nodes[i == b ? k : k - 1].rest));
      pf_prev = pf;
    }
    // Smoothed covariance: the nearer of the two nodes around the sample (ties: the earlier).
    smoothed_block_states(s.prepared, fwd, sm, k, states);
    for (std::size_t i = a + 1; i <= b; ++i) {
      const std::size_t ks = b - i < i - a ? k : k - 1;
      r.smoothed.push_back(make_sample(s, i, states[i - a - 1], sm.cov[ks], fwd.nodes[ks].rest));
    }
  }
  if (s.frame) {
    r.has_origin = true;
    r.origin_lat_deg = s.frame->lat0_deg();
    r.origin_lon_deg = s.frame->lon0_deg();
    r.origin_alt_m = s.frame->h0_m();
  }
  r.gravity_mps2 = s.gravity_mps2;
  r.gravity_source = s.gravity_source;
  r.field = s.field;
  r.declination_deg = s.declination_deg;
  r.declination_source = s.declination_source;
  r.gps_epoch_rate_hz = s.gps_rate_hz;
  r.imu_delay = s.imu_delay;
  r.gyro_noise_rads_rthz = s.prepared.gyro_noise_rads_rthz;
  r.accel_noise_mps2_rthz = s.prepared.accel_noise_mps2_rthz;
  r.noise_source = s.noise_source;
  r.measurement_noise = std::move(adaptation.types);
  r.noise_adapt_passes = adaptation.passes;
  for (int m = 0; m < m_count; ++m)
    r.counts.push_back({meas_names[static_cast<std::size_t>(m)], fwd.counts.accepted[static_cast<std::size_t>(m)],
                        fwd.counts.rejected[static_cast<std::size_t>(m)]});
  r.clipped_samples = s.clipped_samples;
  r.pulse_samples = s.pulse_samples;
  for (const auto& node : fwd.nodes) r.rest_blocks += node.rest ? 1 : 0;
  r.smoother_fallbacks = sm.fallbacks;
  r.gyro_yaw_column = sm.nodes[0].gyro_kz;
  r.gyro_yaw_column_sigma = sm.gyro_kz_var.cwiseMax(0.0).cwiseSqrt();
  r.mag_azimuth_bias_deg = sm.nodes[0].mag_azimuth_bias_rad * deg;
  r.mag_azimuth_bias_sigma_deg = std::sqrt(std::max(0.0, sm.mag_azimuth_bias_var)) * deg;
  r.gps_time_offset_s = sm.nodes[0].gps_time_offset_s;
  r.gps_time_offset_sigma_s = std::sqrt(std::max(0.0, sm.gps_time_offset_var));
  if (const auto& c = fwd.counts; c.accepted[m_gps_reset] > 0)
    s.warnings.push_back(fmt::format("GPS: the filter diverged and was reset {} times (first at t = {:.2f} s, last at {:.2f} s) after "
                                     "{} consecutive fixes failed the gate: before each reset the estimate was wrong with a "
                                     "small sigma; gps_divergence_reset in the counts",
                                     c.accepted[m_gps_reset], c.gps_first_reset_t_s, c.gps_last_reset_t_s,
                                     params.gps_reset_rejections));
  if (sm.fallbacks > 0)
    s.warnings.push_back(fmt::format("smoother: {} blocks kept the forward estimate (singular prediction covariance)", sm.fallbacks));
  r.warnings = std::move(s.warnings);
  return r;
}

}  // namespace bbx::nav
