#include <bbx/fusion/mag_disturbance.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace bbx::fusion {
namespace {

constexpr double rad_per_deg = 3.14159265358979323846 / 180.0;

bool in_range(double v, double lo, double hi) { return std::isfinite(v) && v > lo && v <= hi; }

// |norm - ref_norm| <= norm_tol ref_norm and the angle between the two dip directions <=
// dip_tol (cos of the difference = dot product of the unit vectors).
bool near(double norm_uT, const DipDirection& dip, double ref_norm_uT, const DipDirection& ref_dip,
          const MagDisturbanceCoeffs& c) {
  return std::abs(norm_uT - ref_norm_uT) <= c.p.norm_tol * ref_norm_uT &&
         dip.cos_dip * ref_dip.cos_dip + dip.sin_dip * ref_dip.sin_dip >= c.cos_dip_tol;
}

// Moves the unit vector d towards `to` by the fraction k and renormalises: a low-pass of the
// angle, exact to first order in the (small, within tolerance) difference. The length moves by
// O(k angle^2): one Newton step for 1 / sqrt, exact only for a larger deviation.
void blend(DipDirection& d, const DipDirection& to, double k) {
  const double c = d.cos_dip + k * (to.cos_dip - d.cos_dip), s = d.sin_dip + k * (to.sin_dip - d.sin_dip);
  const double n2 = c * c + s * s;
  const double inv = std::abs(n2 - 1.0) < 1e-4 ? 1.5 - 0.5 * n2 : 1.0 / std::sqrt(n2);
  d.cos_dip = c * inv;
  d.sin_dip = s * inv;
}

}  // namespace

double DipDirection::dip_rad() const { return std::atan2(sin_dip, cos_dip); }

std::vector<std::string> MagDisturbanceParams::validate() const {
  std::vector<std::string> r;
  if (!in_range(norm_tol, 0.0, 1.0)) r.push_back(fmt::format("mag norm_tol = {}: must be in (0, 1]", norm_tol));
  if (!in_range(dip_tol_deg, 0.0, 90.0))
    r.push_back(fmt::format("mag dip_tol_deg = {}: must be in (0, 90]", dip_tol_deg));
  if (!in_range(ref_tau_s, 0.1, 1e6)) r.push_back(fmt::format("mag ref_tau_s = {}: must be in (0.1, 1e6]", ref_tau_s));
  if (!in_range(new_ref_s, 0.0, 1e6)) r.push_back(fmt::format("mag new_ref_s = {}: must be in (0, 1e6]", new_ref_s));
  return r;
}

MagDisturbanceCoeffs make_mag_disturbance_coeffs(const MagDisturbanceParams& params) {
  const auto reasons = params.validate();
  if (!reasons.empty()) {
    std::string text = "invalid magnetic disturbance parameters:";
    for (const auto& r : reasons) text += " " + r + ";";
    throw std::invalid_argument(text);
  }
  return {params, std::cos(params.dip_tol_deg * rad_per_deg)};
}

bool classify_field(MagReference& ref, double horizontal_uT, double down_uT, double dt_s, bool learn,
                    const MagDisturbanceCoeffs& c) {
  const double norm_uT = std::sqrt(horizontal_uT * horizontal_uT + down_uT * down_uT);
  if (!(norm_uT > 0.0)) return false;  // no field: nothing to test or learn
  const DipDirection dip{horizontal_uT / norm_uT, down_uT / norm_uT};
  if (!ref.valid) {  // the first field seen is the reference until proven otherwise
    ref = MagReference{};
    ref.valid = true;
    ref.norm_uT = norm_uT;
    ref.dip = dip;
    return true;
  }
  const MagDisturbanceParams& p = c.p;
  if (near(norm_uT, dip, ref.norm_uT, ref.dip, c)) {
    if (learn) {
      const double k = std::min(1.0, dt_s / p.ref_tau_s);
      ref.norm_uT += k * (norm_uT - ref.norm_uT);
      blend(ref.dip, dip, k);
    }
    ref.disturbed = false;
    ref.disturbed_s = 0.0;
    ref.candidate_s = 0.0;
    return true;
  }
  // Rejected. Track the rejected field's running mean; restart when the field leaves it.
  if (!ref.disturbed || !near(norm_uT, dip, ref.candidate_norm_uT, ref.candidate_dip, c)) {
    ref.candidate_norm_uT = norm_uT;
    ref.candidate_dip = dip;
    ref.candidate_s = 0.0;
  } else {
    ref.candidate_s += dt_s;
    const double k = std::min(1.0, dt_s / std::max(ref.candidate_s, dt_s));  // running mean
    ref.candidate_norm_uT += k * (norm_uT - ref.candidate_norm_uT);
    blend(ref.candidate_dip, dip, k);
  }
  ref.disturbed = true;
  ref.disturbed_s += dt_s;
  if (learn && ref.candidate_s >= p.new_ref_s) {  // steady for long enough: a new environment
    ref.norm_uT = ref.candidate_norm_uT;
    ref.dip = ref.candidate_dip;
    ref.disturbed = false;
    ref.disturbed_s = 0.0;
    ref.candidate_s = 0.0;
    return true;
  }
  return false;
}

}  // namespace bbx::fusion
