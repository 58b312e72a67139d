#pragma once
// Magnetic disturbance detection for the bbx filter (bbx_ahrs.hpp): the measured field's norm
// and dip angle (both independent of heading) are compared with a reference learned while the
// field was accepted (Laidig & Seel 2023, section on magnetic disturbance rejection: norm and
// dip tests). A rejected field that stays steady for long enough becomes the new reference.
//
// The dip is kept as a unit vector (cos dip, sin dip) in the vertical plane of the field, so the
// test |dip - dip_ref| <= dip_tol is one dot product against cos(dip_tol) and no update needs
// trigonometry (the filter's cost, bench/README.md).
#include <string>
#include <vector>

namespace bbx::fusion {

struct MagDisturbanceParams {
  /// The field is rejected while its norm differs from the reference by more than this
  /// fraction [-], (0, 1] ...
  double norm_tol = 0.1;
  /// ... or its dip angle differs by more than this [deg], (0, 90].
  double dip_tol_deg = 6.0;
  /// Time constant with which the reference follows an accepted field [s], (0.1, 1e6].
  double ref_tau_s = 20.0;
  /// A rejected field that stayed within the tolerances of its own running mean for this
  /// long [s], (0, 1e6], becomes the new reference (a new environment, e.g. another garage).
  double new_ref_s = 20.0;

  [[nodiscard]] std::vector<std::string> validate() const;
};

/// Derived once from the parameters.
struct MagDisturbanceCoeffs {
  MagDisturbanceParams p;
  double cos_dip_tol = 1.0;  ///< cos(dip_tol_deg)
};

/// Throws std::invalid_argument listing every reason if params are unusable.
[[nodiscard]] MagDisturbanceCoeffs make_mag_disturbance_coeffs(const MagDisturbanceParams& params);

/// Direction of a field in its vertical plane: (horizontal, downward) components / norm.
struct DipDirection {
  double cos_dip = 1.0;
  double sin_dip = 0.0;  ///< positive when the field points below the horizon
  [[nodiscard]] double dip_rad() const;  ///< for diagnostics (atan2)
};

/// Reference and disturbance state.
struct MagReference {
  bool valid = false;
  double norm_uT = 0.0;
  DipDirection dip;
  bool disturbed = false;
  double disturbed_s = 0.0;  ///< how long the current rejection has lasted [s]
  double candidate_norm_uT = 0.0;
  DipDirection candidate_dip;
  double candidate_s = 0.0;  ///< how long the rejected field stayed near its running mean [s]
};

/// One classification step of a field with horizontal component horizontal_uT (>= 0) and
/// downward component down_uT, dt_s after the previous one. `learn`: the reference may follow
/// an accepted field (false e.g. under large acceleration, where the dip is computed with a
/// doubtful tilt). Returns true if the field is accepted.
bool classify_field(MagReference& ref, double horizontal_uT, double down_uT, double dt_s, bool learn,
                    const MagDisturbanceCoeffs& coeffs);

}  // namespace bbx::fusion
