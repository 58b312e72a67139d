#pragma once
// bbx-fuse --compare's table (docs/fusion.md "--compare"): index,t_s, then for each filter F
// (madgwick, mahony, bbx, bbx_offline) F_qw,F_qx,F_qy,F_qz,F_roll_deg,F_pitch_deg,F_yaw_deg,
// formatted as the orientation CSV (orientation_csv.hpp).
#include <ostream>

#include <bbx/fusion/compare.hpp>

namespace bbx::fusion {

/// Throws std::invalid_argument if the runs differ in length. Check the stream afterwards.
void write_compare_csv(std::ostream& out, const FilterComparison& comparison);

}  // namespace bbx::fusion
