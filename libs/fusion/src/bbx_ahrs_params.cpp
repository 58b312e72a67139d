#include <bbx/fusion/bbx_ahrs.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace bbx::fusion {
namespace {

// Appends a reason unless v is finite and in (lo, hi] (or [lo, hi] with closed_low).
void check(std::vector<std::string>& r, const char* name, double v, double lo, double hi,
           bool closed_low = false) {
  const bool ok = std::isfinite(v) && (closed_low ? v >= lo : v > lo) && v <= hi;
  if (!ok) r.push_back(fmt::format("{} = {}: must be in {}{}, {}]", name, v, closed_low ? "[" : "(", lo, hi));
}

}  // namespace

std::vector<std::string> BbxAhrsParams::validate() const {
  std::vector<std::string> r;
  check(r, "tilt_tau_s", tilt_tau_s, 0.01, 1000.0);
  check(r, "heading_tau_s", heading_tau_s, 0.01, 1000.0);
  check(r, "rest_tilt_tau_s", rest_tilt_tau_s, 0.01, 1000.0);
  check(r, "rest_heading_tau_s", rest_heading_tau_s, 0.01, 1000.0);
  check(r, "heading_max_rate_dps", heading_max_rate_dps, 0.0, 180.0);
  check(r, "heading_doubt_deg", heading_doubt_deg, 0.0, 90.0);
  check(r, "heading_doubt_s", heading_doubt_s, 0.1, 1000.0);
  if (tilt_agree_deg != 0.0) check(r, "tilt_agree_deg", tilt_agree_deg, 0.0, 10.0);
  check(r, "tilt_agree_tau_s", tilt_agree_tau_s, 0.01, 1000.0);
  check(r, "tilt_agree_lp_tau_s", tilt_agree_lp_tau_s, 0.0, 10.0);
  if (accel_gate_mps2 != 0.0) check(r, "accel_gate_mps2", accel_gate_mps2, 0.0, 1000.0);
  check(r, "gravity_mps2", gravity_mps2, 9.7, 9.9, true);
  check(r, "rest_gyro_dps", rest_gyro_dps, 0.0, 90.0);
  check(r, "rest_accel_mps2", rest_accel_mps2, 0.0, 10.0);
  check(r, "rest_min_s", rest_min_s, 0.0, 60.0, true);
  check(r, "rest_bias_tau_s", rest_bias_tau_s, 0.01, 1000.0);
  check(r, "bias_forget_s", bias_forget_s, 0.1, 1e6);
  if (motion_bias_tau_s != 0.0) check(r, "motion_bias_tau_s", motion_bias_tau_s, 1.0, 1e6);
  check(r, "bias_max_dps", bias_max_dps, 0.0, 90.0);
  check(r, "mag_lp_tau_s", mag_lp_tau_s, 0.0, 100.0);
  check(r, "mag_max_reject_s", mag_max_reject_s, 0.0, 1e6);
  check(r, "mag_rejected_rate_factor", mag_rejected_rate_factor, 0.0, 1.0, true);
  for (auto& m : mag.validate()) r.push_back(std::move(m));
  return r;
}

BbxAhrsCoeffs make_bbx_ahrs_coeffs(const BbxAhrsParams& params, double sample_period_s) {
  auto reasons = params.validate();
  if (!std::isfinite(sample_period_s) || sample_period_s <= 0.0 || sample_period_s > 10.0)
    reasons.push_back(fmt::format("sample_period_s = {}: must be in (0, 10] s", sample_period_s));
  if (!reasons.empty()) {
    std::string text = "invalid bbx filter parameters:";
    for (const auto& r : reasons) text += " " + r + ";";
    throw std::invalid_argument(text);
  }
  constexpr double rad_per_deg = 3.14159265358979323846 / 180.0;
  BbxAhrsCoeffs c;
  c.dt_s = sample_period_s;
  c.p = params;
  c.k_tilt = std::min(1.0, sample_period_s / (0.5 * params.tilt_tau_s));
  c.k_heading = std::min(1.0, sample_period_s / params.heading_tau_s);
  c.k_mag_lp = std::min(1.0, sample_period_s / params.mag_lp_tau_s);
  c.k_tilt_agree = std::min(1.0, sample_period_s / (0.5 * params.tilt_agree_tau_s));
  c.k_agree_lp = std::min(1.0, sample_period_s / params.tilt_agree_lp_tau_s);
  c.sin2_agree = params.tilt_agree_deg > 0.0 ? std::pow(std::sin(params.tilt_agree_deg * rad_per_deg), 2) : -1.0;
  c.k_doubt = std::min(1.0, sample_period_s / params.heading_doubt_s);
  c.inv_doubt2 = 1.0 / std::pow(c.k_doubt * params.heading_doubt_deg * rad_per_deg, 2);
  c.k_bias_forget = std::min(1.0, sample_period_s / params.bias_forget_s);
  c.k_motion_bias = params.motion_bias_tau_s > 0.0 ? sample_period_s / params.motion_bias_tau_s : 0.0;
  c.rest_gyro2_rads2 = std::pow(params.rest_gyro_dps * rad_per_deg, 2);
  c.rest_accel2_mps4 = params.rest_accel_mps2 * params.rest_accel_mps2;
  c.bias_max_rads = params.bias_max_dps * rad_per_deg;
  c.max_heading_step_rad = params.heading_max_rate_dps * rad_per_deg * sample_period_s;
  c.k_tilt_rest = std::min(1.0, sample_period_s / (0.5 * params.rest_tilt_tau_s));
  c.k_heading_rest = std::min(1.0, sample_period_s / params.rest_heading_tau_s);
  // Saturation angle of the heading correction: |error| k > max step (no per-update atan2 then).
  const auto cos_sat = [&](double k) {
    const double angle = c.max_heading_step_rad / k;
    return angle < 3.14159265358979323846 ? std::cos(angle) : -2.0;
  };
  c.cos_heading_sat = cos_sat(c.k_heading);
  c.cos_heading_sat_rest = cos_sat(c.k_heading_rest);
  c.mag = make_mag_disturbance_coeffs(params.mag);
  return c;
}

}  // namespace bbx::fusion
