// The m records after the section: ring placement, time base, datasheet SI values and flags.
#include <limits>

#include "section_logs.hpp"

namespace bbx::parse::detail {

std::optional<std::int64_t> finish_imu(ParseResult& r, std::vector<imu::ImuSample> imu,
                                       std::size_t end_line, Diags& diags) {
  constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();
  ImuLog& L = r.imu;
  const ImuHeaderInfo info = read_imu_header(L, diags);
  const Placement pl =
      place_section(imu, L.header, L.ring, end_line, r.counts.m, SectionId::m,
                    "samples kept in address order with t_s = nan", diags);
  L.chronological = pl.chronological;
  L.expected_samples = pl.expected;
  L.missing_samples = pl.missing;
  const std::int64_t tpos = info.trigger_position.value_or(0);
  const bool timed = pl.chronological && info.sample_period_us.has_value();
  const imu::Scales scales = imu::scales_from_codes(info.codes);  // NaN where a code is unknown
  for (std::size_t k = 0; k < imu.size(); ++k) {
    imu::ImuSample& s = imu[k];
    imu::decode(s, scales);  // format 1 records carry no ST1/ST2
    std::uint32_t flags = s.flags;
    if (timed) {
      // In double: exact for any realistic product, no int64 overflow for hostile headers.
      s.t_s = static_cast<double>(pl.pos[k] - tpos) * static_cast<double>(*info.sample_period_us) /
              1e6;
      if (info.trigger_position && pl.pos[k] == *info.trigger_position) {
        flags |= imu::flag_trigger;
        L.trigger_sample = k;
      }
    } else {
      s.t_s = nan_value;
    }
    s.flags = flags;
  }
  L.samples = std::move(imu);
  return info.trigger_position;
}

}  // namespace bbx::parse::detail
