#pragma once
// Main geomagnetic field from IGRF-13 (degree 13), by spherical-harmonic synthesis of the published
// Gauss coefficients (libs/nav/data/igrf13_2015_2025.txt, source cited there; docs/nav.md).
#include <optional>
#include <string>

namespace bbx::nav {

struct GeomagneticField {
  double north_nT = 0.0;  ///< X, geodetic north
  double east_nT = 0.0;   ///< Y
  double down_nT = 0.0;   ///< Z
  double horizontal_nT = 0.0;
  double total_nT = 0.0;
  double declination_deg = 0.0;  ///< east of true north positive
  double inclination_deg = 0.0;  ///< positive down
  /// False when decimal_year is outside the coefficients' span 2015.0-2025.0 (then the secular
  /// variation is extrapolated and the field is less certain; the caller must say so).
  bool within_validity = true;
  std::string source;  ///< model name, e.g. "IGRF-13"
};

/// Field at a WGS84 geodetic point and decimal year (e.g. 2021.5). Returns nullopt for
/// non-finite input, |lat| > 90, or a year outside 2010..2030 (no extrapolation beyond 5 years).
[[nodiscard]] std::optional<GeomagneticField> igrf13(double lat_deg, double lon_deg,
                                                     double height_m, double decimal_year);

/// Decimal year of a UTC calendar date and time of day (Gregorian; leap years counted).
[[nodiscard]] double decimal_year(int year, int month, int day, double seconds_of_day);

}  // namespace bbx::nav
