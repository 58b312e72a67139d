#include <bbx/nav/dump_input.hpp>

#include <utility>

#include <bbx/nav/gps_fix.hpp>
#include <bbx/nav/imu_delay.hpp>
#include <bbx/nav/recorded_gravity.hpp>

namespace bbx::nav {

DumpNavInput dump_nav_input(std::span<const imu::ImuSample> calibrated, const parse::ParseResult& dump,
                            const Eigen::Matrix3d& body_from_mpu) {
  GpsFixes gps = gps_fixes(dump.gps.records);
  return {{calibrated, std::move(gps.fixes), body_from_mpu, recorded_gravity_mps2(dump), imu_filter_delay(dump)},
          gps.untimed};
}

}  // namespace bbx::nav
