// The m header -> datasheet scales, time base, ring and trigger (docs/dump-format.md 6.1).
#include <fmt/format.h>

#include <bbx/imu/scales.hpp>

#include "section_logs.hpp"

namespace bbx::parse::detail {

DiagFn section_diag_fn(Diags& diags, SectionId s) {
  return [&diags, s](Severity sev, DiagKind k, std::size_t line, std::string field,
                     std::string msg) {
    diags.add(sev, k, line, s, std::move(field), std::move(msg));
  };
}

ImuHeaderInfo read_imu_header(ImuLog& L, Diags& diags) {
  const NamedRecord& h = L.header;
  const std::size_t hl = h.begin_line;
  const auto bad = [&](const char* field, std::string msg) {
    diags.add(Severity::error, DiagKind::inconsistent_header, hl, SectionId::m, field,
              std::move(msg));
  };
  ImuHeaderInfo info;
  // Header values are range-checked by their grammar types (u8 ASA, small codes), so the casts
  // keep them; an invalid code is reported here and gives NaN SI values (imu::scales_from_codes).
  if (const auto a = h.integer("accel_fs_code")) {
    info.codes.accel_fs_code = static_cast<int>(*a);
    if (!imu::accel_lsb_per_g(static_cast<int>(*a))) {
      bad("accel_fs_code", fmt::format("accel_fs_code {} not in 0..3", *a));
    }
  }
  if (const auto g = h.integer("gyro_fs_code")) {
    info.codes.gyro_fs_code = static_cast<int>(*g);
    if (!imu::gyro_lsb_per_dps(static_cast<int>(*g))) {
      bad("gyro_fs_code", fmt::format("gyro_fs_code {} not in 0..3", *g));
    }
  }
  if (const auto bits = h.integer("mag_bits")) {
    info.codes.mag_output_bits = static_cast<int>(*bits);
    if (!imu::mag_uT_per_lsb(static_cast<int>(*bits))) {
      bad("mag_bits", fmt::format("mag_bits {} is neither 14 nor 16", *bits));
    }
  }
  const std::array<const char*, 3> asa_names{"asa_x", "asa_y", "asa_z"};
  for (std::size_t k = 0; k < 3; ++k) {
    if (const auto a = h.integer(asa_names[k])) info.codes.mag_asa[k] = static_cast<std::uint8_t>(*a);
  }
  if (const auto period = h.integer("sample_period_us")) {
    if (*period <= 0) {
      bad("sample_period_us", "sample_period_us must be positive");
    } else {
      info.sample_period_us = *period;
      L.sample_period_s = static_cast<double>(*period) * 1e-6;
      const auto div = h.integer("smplrt_div");
      const auto dlpf = h.integer("gyro_dlpf_cfg");
      if (div && dlpf && *dlpf > 0 && *dlpf < 7 && *period != 1000 * (1 + *div)) {
        bad("sample_period_us",
            fmt::format("sample_period_us {} contradicts SMPLRT_DIV {} at 1 kHz internal rate "
                        "(expected {})",
                        *period, *div, 1000 * (1 + *div)));
      }
    }
  }
  L.ring = ring_from_header(h, hl, section_diag_fn(diags, SectionId::m));
  if (const auto trig = h.integer("trigger_address"); trig && *trig >= 0) {
    L.trigger_address = static_cast<std::uint32_t>(*trig);
    if (L.ring && L.ring->first_address) {
      const auto p = ring_position(*L.ring, static_cast<std::uint32_t>(*trig));
      const auto last = ring_position(*L.ring, *L.ring->last_address);
      if (!p || *p > *last) {
        bad("trigger_address",
            fmt::format("trigger_address {} is not a sample slot inside the recorded range",
                        *trig));
      } else {
        info.trigger_position = *p;
      }
    }
  }
  return info;
}

}  // namespace bbx::parse::detail
