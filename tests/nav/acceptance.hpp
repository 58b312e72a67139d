#pragma once
// Issue 12 acceptance 1 bounds (after the first 10 s), one copy for the simulated drives and the
// rig dumps.
#include <algorithm>

#include <gtest/gtest.h>

#include "sim_drive.hpp"

namespace navtest {

/// gps_rms: the fixes' own horizontal RMS error. The simulated receiver's error is a 30 s
/// Gauss-Markov process (1.5 m per axis): its mean over one drive cannot be separated from the
/// position, so the position bound is 3 m or the fixes' own RMS if that is larger.
inline void expect_acceptance_1(const Metrics& m, double gps_rms) {
  EXPECT_LE(m.roll_rms_deg, 1.0);
  EXPECT_LE(m.pitch_rms_deg, 1.0);
  EXPECT_LE(m.roll_max_deg, 2.0);
  EXPECT_LE(m.pitch_max_deg, 2.0);
  EXPECT_LE(m.heading_rms_deg, 1.0);
  EXPECT_LE(m.speed_rms_kmh, 0.3);
  EXPECT_LE(m.speed_max_kmh, 1.0);
  EXPECT_LE(m.position_rms_m, std::max(3.0, gps_rms));
  // The reported horizontal sigma must not understate the error: a white receiver model reported
  // 0.4 m against 1.5-3.5 m errors. One drive holds about one sample of the 30 s receiver error,
  // so the check is a factor of 3, not a chi-square bound.
  EXPECT_LE(m.position_rms_m, 3.0 * m.position_sigma_rms_m);
}

}  // namespace navtest
