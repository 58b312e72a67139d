#include <bbx/fusion/mag_disturbance.hpp>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace bbx::fusion {
namespace {

constexpr double rad_per_deg = 3.14159265358979323846 / 180.0;

bool in_range(double v, double lo, double hi) { return std::isfinite(v) && v > lo && v <= hi; }

bool near(double norm_uT, double dip_rad, double ref_norm_uT, double ref_dip_rad,
          const MagDisturbanceParams& p) {
  return std::abs(norm_uT - ref_norm_uT) <= p.norm_tol * ref_norm_uT &&
         std::abs(dip_rad - ref_dip_rad) <= p.dip_tol_deg * rad_per_deg;
}

}  // namespace

std::vector<std::string> MagDisturbanceParams::validate() const {
  std::vector<std::string> r;
  if (!in_range(norm_tol, 0.0, 1.0)) r.push_back(fmt::format("mag norm_tol = {}: must be in (0, 1]", norm_tol));
  if (!in_range(dip_tol_deg, 0.0, 90.0))
    r.push_back(fmt::format("mag dip_tol_deg = {}: must be in (0, 90]", dip_tol_deg));
  if (!in_range(ref_tau_s, 0.1, 1e6)) r.push_back(fmt::format("mag ref_tau_s = {}: must be in (0.1, 1e6]", ref_tau_s));
  if (!in_range(new_ref_s, 0.0, 1e6)) r.push_back(fmt::format("mag new_ref_s = {}: must be in (0, 1e6]", new_ref_s));
  return r;
}

bool classify_field(MagReference& ref, double norm_uT, double dip_rad, double dt_s, bool learn,
                    const MagDisturbanceParams& p) {
  if (!ref.valid) {  // the first field seen is the reference until proven otherwise
    ref = MagReference{};
    ref.valid = true;
    ref.norm_uT = norm_uT;
    ref.dip_rad = dip_rad;
    return true;
  }
  if (near(norm_uT, dip_rad, ref.norm_uT, ref.dip_rad, p)) {
    if (learn) {
      const double k = std::min(1.0, dt_s / p.ref_tau_s);
      ref.norm_uT += k * (norm_uT - ref.norm_uT);
      ref.dip_rad += k * (dip_rad - ref.dip_rad);
    }
    ref.disturbed = false;
    ref.disturbed_s = 0.0;
    ref.candidate_s = 0.0;
    return true;
  }
  // Rejected. Track the rejected field's running mean; restart when the field leaves it.
  if (!ref.disturbed || !near(norm_uT, dip_rad, ref.candidate_norm_uT, ref.candidate_dip_rad, p)) {
    ref.candidate_norm_uT = norm_uT;
    ref.candidate_dip_rad = dip_rad;
    ref.candidate_s = 0.0;
  } else {
    ref.candidate_s += dt_s;
    const double k = std::min(1.0, dt_s / std::max(ref.candidate_s, dt_s));  // running mean
    ref.candidate_norm_uT += k * (norm_uT - ref.candidate_norm_uT);
    ref.candidate_dip_rad += k * (dip_rad - ref.candidate_dip_rad);
  }
  ref.disturbed = true;
  ref.disturbed_s += dt_s;
  if (learn && ref.candidate_s >= p.new_ref_s) {  // steady for long enough: a new environment
    ref.norm_uT = ref.candidate_norm_uT;
    ref.dip_rad = ref.candidate_dip_rad;
    ref.disturbed = false;
    ref.disturbed_s = 0.0;
    ref.candidate_s = 0.0;
    return true;
  }
  return false;
}

}  // namespace bbx::fusion
