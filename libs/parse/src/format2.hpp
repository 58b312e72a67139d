#pragma once
// Internal: the format-2 parts of a dump (docs/dump-format.md section 13) that the section
// parser hands over: g record stamps, e records, the magnetometer not-new marker. Not installed.
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include <bbx/imu/sample.hpp>
#include <bbx/parse/records.hpp>

#include "ring.hpp"

namespace bbx::parse::detail {

/// The 7 tokens after `altitude_unit` (gps_record_fields_v2); false (with a diagnostic) if one
/// is not a number of its type.
[[nodiscard]] bool decode_gps_stamps(std::span<const std::string_view> tok, std::size_t line,
                                     const DiagFn& diag, GpsStamps& out);

/// One e record payload (event_record_fields); false (with a diagnostic) if malformed.
[[nodiscard]] bool decode_event_record(std::string_view payload, std::size_t line,
                                       const DiagFn& diag, EventRecord& out);

/// Orders the event records by slot and rejects a slot seen twice (duplicate_sample).
void finish_events(EventLog& log, const DiagFn& diag);

/// Chronological samples after SI conversion: a sample whose three magnetometer values are
/// mag_not_new_raw gets flag_mag_not_ready (not flag_mag_overflow) and the previous fresh
/// reading in mag_uT (NaN before the first one); raw counts stay as printed.
void apply_mag_not_new(std::vector<imu::ImuSample>& samples);

}  // namespace bbx::parse::detail
