#pragma once
// A magnetic disturbance added to a finished simulation: an extra field, fixed in the earth
// frame (a passing lorry, a steel structure), present during [start_s, start_s + duration_s).
// It reaches the samples through the true soft-iron matrix like the Earth's field
// (device_errors.hpp, thesis 2.20). Applied in memory to SI samples for fusion tests: the raw
// counts and the register values are left as simulated (a dump of the run would not show it).
#include <Eigen/Core>

#include <bbx/sim/offline_run.hpp>

namespace bbx::sim {

struct MagDisturbance {
  double start_s = 30.0;      ///< onset, on the samples' t_s [s]
  double duration_s = 10.0;   ///< how long it lasts [s], >= 0
  Eigen::Vector3d delta_ned_uT{0.0, 30.0, 0.0};  ///< the extra field in NED [uT]
};

/// Adds the disturbance to result.samples[k].mag_uT and result.truth[k].mag_in_mag_uT. Throws
/// std::invalid_argument for a negative or non-finite duration or a non-finite field.
void add_mag_disturbance(SimResult& result, const MagDisturbance& disturbance);

}  // namespace bbx::sim
