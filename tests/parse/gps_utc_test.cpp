// The RMC date + UTC time decoder (the one place bbx reads them), table-driven against values
// worked out by hand (days from 1970-01-01: 2026-01-01 is day 20454).
#include <gtest/gtest.h>

#include "gps_decode.hpp"

namespace {

using bbx::parse::detail::decode_nmea_utc;

TEST(GpsUtc, ValidStamps) {
  struct Case {
    const char *date, *time;
    int year, month, day;
    double second_of_day;
    std::int64_t days;
  };
  for (const Case& c : {Case{"010126", "000000", 2026, 1, 1, 0.0, 20454},
                        Case{"010126", "123456.250", 2026, 1, 1, 45296.25, 20454},
                        Case{"290224", "235959", 2024, 2, 29, 86399.0, 19782},  // leap day
                        Case{"311299", "235960.5", 2099, 12, 31, 86400.5, 47481},  // leap second
                        Case{"010100", "120000.0", 2000, 1, 1, 43200.0, 10957}}) {
    const auto u = decode_nmea_utc(c.date, c.time);
    ASSERT_TRUE(u) << c.date << " " << c.time;
    EXPECT_EQ(u->year, c.year);
    EXPECT_EQ(u->month, c.month);
    EXPECT_EQ(u->day, c.day);
    EXPECT_DOUBLE_EQ(u->second_of_day, c.second_of_day);
    EXPECT_EQ(u->days_since_1970, c.days);
    EXPECT_DOUBLE_EQ(u->epoch_s(), static_cast<double>(c.days) * 86400.0 + c.second_of_day);
  }
}

TEST(GpsUtc, MalformedOrOutOfRangeIsRejected) {
  for (const auto& [date, time] : std::vector<std::pair<const char*, const char*>>{
           {"310226", "120000"},   // 31 February
           {"290225", "120000"},   // 2025 is not a leap year
           {"011326", "120000"},   // month 13
           {"000126", "120000"},   // day 0
           {"01012", "120000"},    // short date
           {"0101266", "120000"},  // long date
           {"01a126", "120000"},
           {"010126", "240000"},   // hour 24
           {"010126", "126000"},   // minute 60
           {"010126", "120061"},   // second 61
           {"010126", "12000"},    // short time
           {"010126", "120000,5"},
           {"010126", "120000.5x"},
           {"010126", "12-000"},
           {"010126", "1200-1"},
           {"", "120000"},
           {"010126", ""}}) {
    EXPECT_FALSE(decode_nmea_utc(date, time)) << date << " " << time;
  }
}

}  // namespace
