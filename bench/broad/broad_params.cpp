#include "broad_params.hpp"

#include <stdexcept>
#include <utility>

#include <bbx/fusion/ecompass.hpp>
#include <bbx/fusion/filter_runs.hpp>

namespace bbx::bench {
namespace {

std::vector<std::pair<std::string, double*>> table(BenchParams& p) {
  auto& b = p.bbx;
  return {{"madgwick.beta", &p.madgwick.beta},
          {"mahony.kp", &p.mahony.kp},
          {"mahony.ki", &p.mahony.ki},
          {"mahony.mag_weight", &p.mahony.mag_weight},
          {"bbx.tilt_tau_s", &b.tilt_tau_s},
          {"bbx.heading_tau_s", &b.heading_tau_s},
          {"bbx.heading_max_rate_dps", &b.heading_max_rate_dps},
          {"bbx.heading_doubt_deg", &b.heading_doubt_deg},
          {"bbx.heading_doubt_s", &b.heading_doubt_s},
          {"bbx.tilt_agree_deg", &b.tilt_agree_deg},
          {"bbx.tilt_agree_tau_s", &b.tilt_agree_tau_s},
          {"bbx.tilt_agree_lp_tau_s", &b.tilt_agree_lp_tau_s},
          {"bbx.rest_tilt_tau_s", &b.rest_tilt_tau_s},
          {"bbx.rest_heading_tau_s", &b.rest_heading_tau_s},
          {"bbx.accel_gate_mps2", &b.accel_gate_mps2},
          {"bbx.gravity_mps2", &b.gravity_mps2},
          {"bbx.rest_gyro_dps", &b.rest_gyro_dps},
          {"bbx.rest_accel_mps2", &b.rest_accel_mps2},
          {"bbx.rest_min_s", &b.rest_min_s},
          {"bbx.rest_bias_tau_s", &b.rest_bias_tau_s},
          {"bbx.bias_forget_s", &b.bias_forget_s},
          {"bbx.motion_bias_tau_s", &b.motion_bias_tau_s},
          {"bbx.bias_max_dps", &b.bias_max_dps},
          {"bbx.mag_lp_tau_s", &b.mag_lp_tau_s},
          {"bbx.mag_max_reject_s", &b.mag_max_reject_s},
          {"bbx.mag_rejected_rate_factor", &b.mag_rejected_rate_factor},
          {"bbx.mag.norm_tol", &b.mag.norm_tol},
          {"bbx.mag.dip_tol_deg", &b.mag.dip_tol_deg},
          {"bbx.mag.ref_tau_s", &b.mag.ref_tau_s},
          {"bbx.mag.new_ref_s", &b.mag.new_ref_s}};
}

}  // namespace

void set_param(BenchParams& p, const std::string& s) {
  const auto eq = s.find('=');
  if (eq == std::string::npos) throw std::invalid_argument("--set needs NAME=VALUE: " + s);
  const std::string name = s.substr(0, eq);
  for (auto& [n, ptr] : table(p))
    if (n == name) {
      std::size_t used = 0;
      const std::string v = s.substr(eq + 1);
      const double x = std::stod(v, &used);
      if (used != v.size()) throw std::invalid_argument("not a number: " + v);
      *ptr = x;
      return;
    }
  throw std::invalid_argument("unknown parameter " + name + " (see --list-params)");
}

std::vector<std::string> param_names(BenchParams& p) {
  std::vector<std::string> out;
  for (auto& e : table(p)) out.push_back(e.first);
  return out;
}

std::vector<Eigen::Quaterniond> run_filter(const BroadTrial& t, const BenchParams& p) {
  const fusion::AlignedInputs in{t.gyro_rads, t.accel_mps2, t.mag_uT};
  const double dt = 1.0 / t.sampling_rate_hz;
  if (p.filter == "bbx") return fusion::run_bbx(in, p.bbx, dt, std::nullopt);
  if (p.filter == "bbx-offline") return fusion::run_bbx_offline(in, p.bbx, dt, std::nullopt);
  const Eigen::Quaterniond q0 = fusion::ecompass_nwu_from_f(t.accel_mps2[0], t.mag_uT[0]);
  if (p.filter == "madgwick") return fusion::run_madgwick(in, p.madgwick, dt, q0);
  if (p.filter == "mahony") return fusion::run_mahony(in, p.mahony, dt, q0);
  throw std::invalid_argument("unknown filter " + p.filter);
}

}  // namespace bbx::bench
