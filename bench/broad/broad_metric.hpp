#pragma once
// BROAD's orientation error metric (../shared/broad/README.md "The metric"; Laidig et al. 2021):
// e = q_est (x) conj(q_opt) in the earth frame; total 2 acos|e_w|, heading 2 atan|e_z / e_w|,
// inclination 2 acos sqrt(e_w^2 + e_z^2); RMS over the scored samples with valid truth.
#include <cstddef>
#include <vector>

#include <Eigen/Geometry>

namespace bbx::bench {

struct BroadErrors {
  double total_deg = 0.0, heading_deg = 0.0, inclination_deg = 0.0;  ///< RMS
  std::size_t scored = 0;  ///< samples with movement = 1 and valid truth
};

/// est_nwu_from_sensor from a bbx filter (NWU earth frame, converted to ENU here).
[[nodiscard]] BroadErrors broad_errors(const std::vector<Eigen::Quaterniond>& est_nwu_from_sensor,
                                       const std::vector<Eigen::Quaterniond>& truth_enu_from_sensor,
                                       const std::vector<bool>& movement);

/// Prints, once per second of the trial: t, |mag|, the field's dip under the true attitude, and
/// the signed heading and the inclination error of the estimate [deg] (a tuning aid).
void print_trace(const struct BroadTrial& trial, const std::vector<Eigen::Quaterniond>& est_nwu_from_sensor);

}  // namespace bbx::bench
