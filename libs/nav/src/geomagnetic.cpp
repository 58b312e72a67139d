// Spherical-harmonic synthesis of the IGRF main field (docs/nav.md "Geomagnetic field"):
// potential V = a sum_n (a/r)^(n+1) sum_m (g_nm cos m phi + h_nm sin m phi) P_nm(cos theta),
// Schmidt semi-normalised P_nm, B = -grad V in geocentric spherical coordinates, then rotated by
// the geodetic-geocentric latitude difference into geodetic north/east/down.
#include <bbx/nav/geomagnetic.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <numbers>
#include <string_view>

#include <Eigen/Core>

#include <bbx/nav/wgs84.hpp>

#include "igrf13_text.hpp"

namespace bbx::nav {
namespace {

constexpr int max_degree = 13;
constexpr double reference_radius_m = 6371200.0;
constexpr double rad = std::numbers::pi / 180.0;

struct Coefficients {
  // (n, m) for g and h at the year asked.
  Eigen::Matrix<double, max_degree + 1, max_degree + 1> g = decltype(g)::Zero(), h = decltype(h)::Zero();
};

double parse_number(std::string_view token) {
  double v = 0.0;
  std::from_chars(token.data(), token.data() + token.size(), v);
  return v;
}

// 2015..2020: linear between the two main fields; from 2020: IGRF 2020.0 + SV (t - 2020).
Coefficients coefficients_at(double year) {
  Coefficients c;
  const std::string_view text = detail::igrf13_text();
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    if (line.empty() || (line[0] != 'g' && line[0] != 'h')) continue;
    std::array<std::string_view, 6> f{};
    std::size_t k = 0, i = 0;
    while (k < f.size() && i < line.size()) {
      while (i < line.size() && line[i] == ' ') ++i;
      const std::size_t j = std::min(line.find(' ', i), line.size());
      if (j > i) f[k++] = line.substr(i, j - i);
      i = j;
    }
    if (k != f.size()) continue;
    const int n = static_cast<int>(parse_number(f[1]));
    const int m = static_cast<int>(parse_number(f[2]));
    if (n < 1 || n > max_degree || m < 0 || m > n) continue;
    const double c2015 = parse_number(f[3]), c2020 = parse_number(f[4]), sv = parse_number(f[5]);
    const double v = year < 2020.0 ? c2015 + (c2020 - c2015) * (year - 2015.0) / 5.0
                                   : c2020 + sv * (year - 2020.0);
    (line[0] == 'g' ? c.g : c.h)(n, m) = v;
  }
  return c;
}

}  // namespace

double decimal_year(int year, int month, int day, double seconds_of_day) {
  static constexpr std::array<int, 12> days_before{0, 31, 59, 90, 120, 151, 181, 212, 243, 273, 304, 334};
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  const int m = std::clamp(month, 1, 12);
  const double doy = days_before[static_cast<std::size_t>(m - 1)] + (leap && m > 2 ? 1 : 0) + (day - 1) +
                     seconds_of_day / 86400.0;
  return year + doy / (leap ? 366.0 : 365.0);
}

std::optional<GeomagneticField> igrf13(double lat_deg, double lon_deg, double height_m,
                                       double year) {
  if (!std::isfinite(lat_deg) || !std::isfinite(lon_deg) || !std::isfinite(height_m) ||
      !std::isfinite(year) || std::abs(lat_deg) > 90.0 || year < 2010.0 || year > 2030.0)
    return std::nullopt;
  const Coefficients c = coefficients_at(year);
  // Geocentric radius, colatitude and the rotation angle to the geodetic frame.
  const Eigen::Vector3d ecef = ecef_from_geodetic(lat_deg, lon_deg, height_m);
  const double p = std::hypot(ecef.x(), ecef.y());
  const double r = ecef.norm();
  const double lat_gc = std::atan2(ecef.z(), p);
  const double delta = lat_deg * rad - lat_gc;
  const double theta = std::numbers::pi / 2.0 - lat_gc;
  const double ct = std::cos(theta);
  double st = std::sin(theta);
  if (st < 1e-10) st = 1e-10;  // at a pole B_phi's 1/sin(theta) is finite in the limit; avoid 0/0
  const double phi = lon_deg * rad;

  // Schmidt semi-normalised P_nm(theta) and dP_nm/dtheta by the standard recurrences.
  Eigen::Matrix<double, max_degree + 1, max_degree + 1> P = decltype(P)::Zero(), dP = decltype(dP)::Zero();
  P(0, 0) = 1.0;
  for (int n = 1; n <= max_degree; ++n) {
    if (n == 1) {
      P(1, 1) = st;
      dP(1, 1) = ct;
    } else {
      const double k = std::sqrt((2.0 * n - 1.0) / (2.0 * n));
      P(n, n) = k * st * P(n - 1, n - 1);
      dP(n, n) = k * (ct * P(n - 1, n - 1) + st * dP(n - 1, n - 1));
    }
    for (int m = 0; m < n; ++m) {
      const double den = std::sqrt(static_cast<double>(n * n - m * m));
      const double prev2 = n >= 2 && m <= n - 2 ? std::sqrt(static_cast<double>((n - 1) * (n - 1) - m * m)) : 0.0;
      const double p2 = n >= 2 && m <= n - 2 ? P(n - 2, m) : 0.0;
      const double dp2 = n >= 2 && m <= n - 2 ? dP(n - 2, m) : 0.0;
      P(n, m) = ((2.0 * n - 1.0) * ct * P(n - 1, m) - prev2 * p2) / den;
      dP(n, m) = ((2.0 * n - 1.0) * (ct * dP(n - 1, m) - st * P(n - 1, m)) - prev2 * dp2) / den;
    }
  }

  double br = 0.0, bt = 0.0, bp = 0.0;
  const double ar = reference_radius_m / r;
  double ratio = ar * ar;  // (a/r)^(n+2) for n = 0
  for (int n = 1; n <= max_degree; ++n) {
    ratio *= ar;
    for (int m = 0; m <= n; ++m) {
      const double cm = std::cos(m * phi), sm = std::sin(m * phi);
      const double gh = c.g(n, m) * cm + c.h(n, m) * sm;
      br += (n + 1) * ratio * gh * P(n, m);
      bt -= ratio * gh * dP(n, m);
      bp += ratio * m * (c.g(n, m) * sm - c.h(n, m) * cm) * P(n, m) / st;
    }
  }
  // Geocentric X (north), Y (east), Z (down), then rotate by delta into geodetic axes.
  const double xc = -bt, yc = bp, zc = -br;
  GeomagneticField f;
  f.north_nT = xc * std::cos(delta) + zc * std::sin(delta);
  f.east_nT = yc;
  f.down_nT = zc * std::cos(delta) - xc * std::sin(delta);
  f.horizontal_nT = std::hypot(f.north_nT, f.east_nT);
  f.total_nT = std::hypot(f.horizontal_nT, f.down_nT);
  f.declination_deg = std::atan2(f.east_nT, f.north_nT) / rad;
  f.inclination_deg = std::atan2(f.down_nT, f.horizontal_nT) / rad;
  f.within_validity = year >= 2015.0 && year <= 2025.0;
  f.source = "IGRF-13";
  return f;
}

}  // namespace bbx::nav
