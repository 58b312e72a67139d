// Forward pass: nominal strapdown at every sample, covariance and measurements once per block
// (docs/nav.md "Propagation", "Process noise").
#include <algorithm>
#include <cmath>

#include "prepared.hpp"

namespace bbx::nav::detail {
namespace {

// exp(-T / tau) of the Gauss-Markov receiver error; 0 when it is not modelled (tau = 0).
double gps_decay(const NavParams& prm, double T) {
  return prm.gps_error_correlation_s > 0.0 ? std::exp(-T / prm.gps_error_correlation_s) : 0.0;
}

}  // namespace

Cov process_noise(const Prepared& in, const NavParams& prm, const NoiseInputs& noise) {
  const double T = noise.duration_s, rotation_rad = noise.rotation_rad;
  const auto clipped = noise.clipped;
  Cov Q = Cov::Zero();
  const double sg2 = in.gyro_noise_rads_rthz * in.gyro_noise_rads_rthz;
  const double sa2 = in.accel_noise_mps2_rthz * in.accel_noise_mps2_rthz;
  const double sc2 = static_cast<double>(clipped) * prm.clipped_velocity_sigma_mps * prm.clipped_velocity_sigma_mps;
  // Roll/pitch gyro columns: the attitude variance grows to k^2 (S + r)^2 over a manoeuvre, one
  // coherent error (NavParams::gyro_scale_coherence_s): the step is k^2 ((S + r)^2 - S^2).
  const double k2 = prm.gyro_scale_uncertainty * prm.gyro_scale_uncertainty;
  const double scale_var = k2 * rotation_rad * (2.0 * noise.prior_rotation_rad + rotation_rad);
  for (int k = 0; k < 3; ++k) {
    Q(ia + k, ia + k) = sg2 * T + scale_var;
    Q(iv + k, iv + k) = sa2 * T + sc2;
    Q(ip + k, ip + k) = sa2 * T * T * T / 3.0 + sc2 * T * T / 4.0;
    Q(iv + k, ip + k) = Q(ip + k, iv + k) = sa2 * T * T / 2.0 + sc2 * T / 2.0;
    Q(ibg + k, ibg + k) = prm.gyro_bias_walk_rads_rts * prm.gyro_bias_walk_rads_rts * T;
    Q(iba + k, iba + k) = prm.accel_bias_walk_mps2_rts * prm.accel_bias_walk_mps2_rts * T;
  }
  // Q = sigma^2 (1 - exp(-2T/tau)) keeps a first-order Gauss-Markov variance at sigma^2
  // (BrownHwang2012 ch. 2); the receiver error as a state: Petovello2009.
  const double d = gps_decay(prm, T), sh = in.gps_error_sigma_h_m, sv = in.gps_error_sigma_v_m;
  Q(igps, igps) = Q(igps + 1, igps + 1) = sh * sh * (1.0 - d * d);
  Q(igps + 2, igps + 2) = sv * sv * (1.0 - d * d);
  return Q;
}

ForwardRun run_forward(const Prepared& in, const NavParams& prm) {
  ForwardRun out;
  run_forward(in, prm, out);
  return out;
}

void run_forward(const Prepared& in, const NavParams& prm, ForwardRun& out) {
  const std::size_t n = in.t_s.size();
  const auto bs = static_cast<std::size_t>(prm.block_samples);
  out.nodes.clear();  // capacity kept: a rerun (noise_adapt.cpp) touches no fresh pages
  out.added_noise.clear();
  out.counts = {};
  out.first_course_alignment_node.reset();
  out.nodes.reserve((n - 1) / bs + 2);

  Nominal x = in.x0;
  Cov P = in.p0;
  std::size_t next_gps = 0;
  // GPS epochs before the first sample cannot be placed; they are counted as rejected.
  while (next_gps < in.gps.size() && in.gps[next_gps].t_epoch_s < in.t_s.front()) {
    out.counts.rejected[m_gps_position] += 1;
    ++next_gps;
  }
  double last_pulse_t = -1e300;
  {
    Node& node0 = out.nodes.emplace_back();
    node0.sample = 0;
    node0.predicted = x;
    if (in.pulse[0]) last_pulse_t = in.t_s[0];
    BlockSummary b{0, 0, in.t_s[0] - last_pulse_t <= prm.pulse_hold_s, Vec3::Zero(), in.mag[0]};
    Cov added = Cov::Zero();
    node0.rest = update_node(in, prm, b, next_gps, in.t_s[0], x, P, out.counts, added);
    node0.filtered = x;
    node0.p_filt = PackedCov(P);
  }

  BlockTransition bt;
  std::size_t first = 1;
  double prior_rotation = 0.0;
  while (first < n) {
    const std::size_t last = std::min(n - 1, first + bs - 1);
    bt.reset(x.q.toRotationMatrix());
    const Vec3 v_start = x.v;
    std::size_t clipped = 0;
    double rotation = 0.0;
    Vec3 mag_ned = Vec3::Zero();
    for (std::size_t i = first; i <= last; ++i) {
      const double dt = in.t_s[i] - in.t_s[i - 1];
      const Vec3 w = 0.5 * (in.gyro[i - 1] + in.gyro[i]);
      const Vec3 f = 0.5 * (in.accel[i - 1] + in.accel[i]);
      const Vec3 wc = corrected_rate(x, w);
      bt.add(x.q.toRotationMatrix(), f - x.ba, wc.z(), dt);
      integrate(x, w, f, dt, in.earth);
      mag_ned += x.q * in.mag[i];
      rotation += wc.head<2>().norm() * dt;  // the z rate's share is the gyro_kz state
      if (in.clipped[i]) ++clipped;
      if (in.pulse[i]) last_pulse_t = in.t_s[i];
    }
    Node& node = out.nodes.emplace_back();
    node.sample = last;
    node.phi = bt.phi(x.q.toRotationMatrix());
    node.phi.gps_decay = gps_decay(prm, bt.duration_s());
    x.gps_err *= node.phi.gps_decay;
    prior_rotation *= std::exp(-bt.duration_s() / prm.gyro_scale_coherence_s);
    node.noise = {bt.duration_s(), rotation, prior_rotation, clipped};
    prior_rotation += rotation;
    P = node.phi.propagate(P, process_noise(in, prm, node.noise));
    node.predicted = x;
    BlockSummary b{first, last, in.t_s[last] - last_pulse_t <= prm.pulse_hold_s,
                   (x.v - v_start) / std::max(bt.duration_s(), 1e-9),
                   x.q.conjugate() * mag_ned / static_cast<double>(last - first + 1)};
    Cov added = Cov::Zero();
    const std::size_t aligned_before = out.counts.accepted[m_course_align];
    node.rest = update_node(in, prm, b, next_gps, in.t_s[last], x, P, out.counts, added);
    if (aligned_before == 0 && out.counts.accepted[m_course_align] > 0 && out.counts.accepted[m_mag_heading] == 0)
      out.first_course_alignment_node = out.nodes.size() - 1;
    if (!added.isZero(0.0)) out.added_noise.emplace_back(out.nodes.size() - 1, added);
    node.filtered = x;
    node.p_filt = PackedCov(P);
    first = last + 1;
  }
  // Epochs after the last sample: nothing to apply them to.
  for (; next_gps < in.gps.size(); ++next_gps) out.counts.rejected[m_gps_position] += 1;
}

void forward_block_states(const Prepared& in, const ForwardRun& fwd, std::size_t k, std::vector<Nominal>& out) {
  const std::size_t a = fwd.nodes[k - 1].sample, b = fwd.nodes[k].sample;
  out.clear();
  Nominal x = fwd.nodes[k - 1].filtered;
  for (std::size_t i = a + 1; i < b; ++i) {
    integrate(x, 0.5 * (in.gyro[i - 1] + in.gyro[i]), 0.5 * (in.accel[i - 1] + in.accel[i]),
              in.t_s[i] - in.t_s[i - 1], in.earth);
    out.push_back(x);
  }
  out.push_back(fwd.nodes[k].filtered);
}

}  // namespace bbx::nav::detail
