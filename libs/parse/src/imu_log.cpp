// The m records after the section: ring placement, time base, datasheet SI values and flags.
#include <cmath>
#include <limits>

#include <bbx/parse/scales.hpp>

#include "section_logs.hpp"

namespace bbx::parse::detail {

std::optional<std::int64_t> finish_imu(ParseResult& r, std::vector<ImuSample> imu,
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
  // Per-axis factors raw -> SI; NaN propagates when a scale is unknown.
  const double a_k = info.accel_lsb_per_g ? standard_gravity_mps2 / *info.accel_lsb_per_g : nan_value;
  const double g_k = info.gyro_lsb_per_dps ? rad_per_deg / *info.gyro_lsb_per_dps : nan_value;
  std::array<double, 3> h_k{};
  for (std::size_t a = 0; a < 3; ++a) {
    h_k[a] = info.mag_uT_per_lsb && info.asa[a] ? mag_asa_factor(*info.asa[a]) * *info.mag_uT_per_lsb
                                                : nan_value;
  }
  const int mag_lim = info.mag_max_abs_counts.value_or(32768);
  for (std::size_t k = 0; k < imu.size(); ++k) {
    ImuSample& s = imu[k];
    std::uint32_t flags = s.flags;
    for (std::size_t a = 0; a < 3; ++a) {
      const std::int16_t ar = s.accel_raw.xyz[a];
      const std::int16_t gr = s.gyro_raw.xyz[a];
      const std::int16_t hr = s.mag_raw.xyz[a];
      const auto ai = static_cast<Eigen::Index>(a);
      s.accel_mps2[ai] = ar * a_k;
      s.gyro_rads[ai] = gr * g_k;
      s.mag_uT[ai] = hr * h_k[a];
      if (ar == -32768 || ar == 32767) flags |= flag_accel_saturated;
      if (gr == -32768 || gr == 32767) flags |= flag_gyro_saturated;
      if (std::abs(static_cast<int>(hr)) > mag_lim) flags |= flag_mag_overflow;
    }
    if (timed) {
      // In double: exact for any realistic product, no int64 overflow for hostile headers.
      s.t_s = static_cast<double>(pl.pos[k] - tpos) * static_cast<double>(*info.sample_period_us) /
              1e6;
      if (info.trigger_position && pl.pos[k] == *info.trigger_position) {
        flags |= flag_trigger;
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
