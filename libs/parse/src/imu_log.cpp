// The m records after the section: ring placement, time base, datasheet SI values and flags;
// format 2's magnetometer "not new" marker (docs/dump-format.md 13).
#include <limits>

#include <bbx/parse/grammar.hpp>

#include "section_logs.hpp"

namespace bbx::parse::detail {
namespace {

bool mag_not_new(const imu::ImuSample& s) {
  const auto& h = s.mag_raw.xyz;
  return h[0] == mag_not_new_raw && h[1] == mag_not_new_raw && h[2] == mag_not_new_raw;
}

}  // namespace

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
  const bool v2 = r.format_version >= 2;
  // Format 2: a not-new reading (ST1.DRDY clear) is printed as the marker and holds the last
  // fresh reading (in time order; NaN before the first one or after an overflow).
  Eigen::Vector3d held = Eigen::Vector3d::Constant(nan_value);
  for (std::size_t k = 0; k < imu.size(); ++k) {
    imu::ImuSample& s = imu[k];
    if (v2 && mag_not_new(s)) {
      const std::uint32_t before = s.flags;
      imu::decode(s, scales, imu::MagStatus{0x00, 0x10});
      // The marker's own magnitude is not an overflow: keep only the flags it did not cause.
      s.flags = (s.flags & ~static_cast<std::uint32_t>(imu::flag_mag_overflow)) |
                (before & imu::flag_mag_overflow);
      s.mag_uT = pl.chronological ? held : Eigen::Vector3d::Constant(nan_value);
    } else {
      imu::decode(s, scales);  // format 1 records carry no ST1/ST2
      held = (s.flags & imu::flag_mag_overflow) == 0 ? s.mag_uT
                                                     : Eigen::Vector3d::Constant(nan_value);
    }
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
