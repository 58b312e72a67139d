#pragma once
// Internal: decode the raw NMEA-derived text of a g record (gps_dados fields) into numbers. The raw
// text is always kept; a value that does not decode stays empty and is reported by the caller.
#include <optional>
#include <string_view>

#include <bbx/parse/records.hpp>

namespace bbx::parse::detail {

/// Plain decimal number as NMEA prints it: -?digits(.digits)?
[[nodiscard]] std::optional<double> decode_nmea_number(std::string_view s);

/// ddmm.mmmm (lat, 2 degree digits) or dddmm.mmmm (lon, 3 degree digits) plus hemisphere letter
/// to signed degrees (south/west negative). nullopt if malformed or minutes >= 60.
[[nodiscard]] std::optional<double> decode_nmea_angle(std::string_view value, std::string_view hemi,
                                                      int degree_digits, char positive,
                                                      char negative);

/// RMC date ddmmyy and time hhmmss(.sss) to a UtcStamp; nullopt if either is malformed or out of
/// range (month 1..12, day within the month, hh < 24, mm < 60, ss < 61).
[[nodiscard]] std::optional<UtcStamp> decode_nmea_utc(std::string_view date, std::string_view time);

}  // namespace bbx::parse::detail
