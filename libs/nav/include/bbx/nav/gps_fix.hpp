#pragma once
// One GPS epoch as the navigator uses it, decoded from a dump's GPS record (docs/nav.md "GPS").
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include <bbx/parse/records.hpp>

namespace bbx::nav {

struct GpsFix {
  double t_record_s = 0.0;  ///< IMU time base of the sample the record was stored with
  double t_fix_s = 0.0;     ///< the fix instant on the IMU time base (parse: fix_t_s)
  /// All fields from one epoch (format 2); false: firmware 1's GGA/GSA fields are one epoch old.
  bool epoch_coherent = false;
  bool valid = false;       ///< RMC status A
  std::optional<double> lat_deg, lon_deg, alt_m;
  std::optional<double> speed_mps;   ///< RMC speed over ground
  std::optional<double> course_deg;  ///< RMC course over ground, true
  std::optional<double> hdop, vdop;
  std::optional<int> satellites;
  std::optional<double> decimal_year;  ///< from the RMC date and UTC time
  std::size_t line = 0;                ///< dump line (0 if not from a dump)
};

/// Every GPS record, in order. Records without a time on the IMU time base are left out and
/// counted in `untimed` (their position cannot be placed on the sample clock).
struct GpsFixes {
  std::vector<GpsFix> fixes;
  std::size_t untimed = 0;
};
[[nodiscard]] GpsFixes gps_fixes(std::span<const parse::GpsRecord> records);

}  // namespace bbx::nav
