#include "gps_decode.hpp"

#include <charconv>
#include <chrono>
#include <cstddef>

namespace bbx::parse::detail {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

bool well_formed_number(std::string_view s) {
  std::size_t i = 0;
  if (i < s.size() && s[i] == '-') ++i;
  const std::size_t int_start = i;
  while (i < s.size() && is_digit(s[i])) ++i;
  if (i == int_start) return false;
  if (i == s.size()) return true;
  if (s[i] != '.') return false;
  ++i;
  const std::size_t frac_start = i;
  while (i < s.size() && is_digit(s[i])) ++i;
  return i == s.size() && i > frac_start;
}

}  // namespace

std::optional<double> decode_nmea_number(std::string_view s) {
  if (!well_formed_number(s)) return std::nullopt;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<double> decode_nmea_angle(std::string_view value, std::string_view hemi,
                                        int degree_digits, char positive, char negative) {
  const auto dd = static_cast<std::size_t>(degree_digits);
  if (value.size() < dd + 2 || value.front() == '-' || !well_formed_number(value)) {
    return std::nullopt;
  }
  const std::size_t dot = value.find('.');
  if ((dot == std::string_view::npos ? value.size() : dot) != dd + 2) return std::nullopt;
  int deg = 0;
  for (std::size_t i = 0; i < dd; ++i) deg = deg * 10 + (value[i] - '0');
  const auto minutes = decode_nmea_number(value.substr(dd));
  if (!minutes || *minutes >= 60.0) return std::nullopt;
  const double v = deg + *minutes / 60.0;
  if (v > (degree_digits == 2 ? 90.0 : 180.0)) return std::nullopt;
  if (hemi.size() != 1) return std::nullopt;
  if (hemi[0] == positive) return v;
  if (hemi[0] == negative) return -v;
  return std::nullopt;
}

namespace {

std::optional<int> two_digits(std::string_view s, std::size_t at) {
  if (s.size() < at + 2 || s[at] < '0' || s[at] > '9' || s[at + 1] < '0' || s[at + 1] > '9')
    return std::nullopt;
  return (s[at] - '0') * 10 + (s[at + 1] - '0');
}

}  // namespace

std::optional<UtcStamp> decode_nmea_utc(std::string_view date, std::string_view time) {
  if (date.size() != 6 || time.size() < 6 || (time.size() > 6 && time[6] != '.')) return std::nullopt;
  const auto dd = two_digits(date, 0), mo = two_digits(date, 2), yy = two_digits(date, 4);
  const auto hh = two_digits(time, 0), mi = two_digits(time, 2);
  const auto ss = decode_nmea_number(time.substr(4));
  if (!dd || !mo || !yy || !hh || !mi || !ss || time[4] == '-') return std::nullopt;
  const std::chrono::year_month_day ymd{std::chrono::year{2000 + *yy},
                                        std::chrono::month{static_cast<unsigned>(*mo)},
                                        std::chrono::day{static_cast<unsigned>(*dd)}};
  if (!ymd.ok() || *hh > 23 || *mi > 59 || *ss >= 61.0) return std::nullopt;
  UtcStamp u;
  u.year = 2000 + *yy;
  u.month = *mo;
  u.day = *dd;
  u.second_of_day = *hh * 3600.0 + *mi * 60.0 + *ss;
  u.days_since_1970 = std::chrono::sys_days{ymd}.time_since_epoch().count();
  return u;
}

}  // namespace bbx::parse::detail
