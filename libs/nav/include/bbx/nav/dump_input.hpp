#pragma once
// The navigator's input for a parsed dump, in one place for bbx-nav, bbx-event and bbx-report:
// the calibrated samples, the dump's GPS records as fixes (gps_fix.hpp), its recorded local
// gravity (recorded_gravity.hpp) and the low-pass delays of its DLPF codes (imu_delay.hpp).
//   const auto in = bbx::nav::dump_nav_input(calibrated, dump, mounting.body_from_mpu);
//   const auto r = bbx::nav::navigate(in.input, params);
#include <cstddef>
#include <span>

#include <Eigen/Core>

#include <bbx/imu/sample.hpp>
#include <bbx/nav/navigate.hpp>
#include <bbx/parse/dump.hpp>

namespace bbx::nav {

struct DumpNavInput {
  NavInput input;               ///< refers to `calibrated` (not copied): keep it alive
  std::size_t gps_untimed = 0;  ///< GPS records without a fix time (GpsFixes::untimed), not used
};

[[nodiscard]] DumpNavInput dump_nav_input(std::span<const imu::ImuSample> calibrated, const parse::ParseResult& dump,
                                          const Eigen::Matrix3d& body_from_mpu);

}  // namespace bbx::nav
