#include <bbx/nav/wgs84.hpp>

#include <cmath>
#include <numbers>

namespace bbx::nav {
namespace {
constexpr double rad = std::numbers::pi / 180.0;
constexpr double gravity_equator_mps2 = 9.7803253359;  // WGS84 normal gravity at the equator
constexpr double somigliana_k = 1.93185265241e-3;      // (b g_pole) / (a g_equator) - 1
constexpr double flattening = 1.0 / 298.257223563;
constexpr double gm_m3ps2 = 3.986004418e14;
}  // namespace

double normal_gravity_mps2(double lat_deg, double height_m) {
  const double s2 = std::pow(std::sin(lat_deg * rad), 2);
  const double g0 = gravity_equator_mps2 * (1.0 + somigliana_k * s2) / std::sqrt(1.0 - wgs84_e2 * s2);
  // Height expansion, NIMA TR8350.2 (4-3), with m = w^2 a^2 b / GM.
  const double b = wgs84_a_m * (1.0 - flattening);
  const double m = earth_rate_rads * earth_rate_rads * wgs84_a_m * wgs84_a_m * b / gm_m3ps2;
  const double h = height_m;
  return g0 * (1.0 - 2.0 / wgs84_a_m * (1.0 + flattening + m - 2.0 * flattening * s2) * h +
               3.0 / (wgs84_a_m * wgs84_a_m) * h * h);
}

double meridian_radius_m(double lat_deg) {
  const double s2 = std::pow(std::sin(lat_deg * rad), 2);
  return wgs84_a_m * (1.0 - wgs84_e2) / std::pow(1.0 - wgs84_e2 * s2, 1.5);
}

double transverse_radius_m(double lat_deg) {
  const double s2 = std::pow(std::sin(lat_deg * rad), 2);
  return wgs84_a_m / std::sqrt(1.0 - wgs84_e2 * s2);
}

Eigen::Vector3d ecef_from_geodetic(double lat_deg, double lon_deg, double height_m) {
  const double lat = lat_deg * rad, lon = lon_deg * rad;
  const double re = transverse_radius_m(lat_deg);
  return {(re + height_m) * std::cos(lat) * std::cos(lon),
          (re + height_m) * std::cos(lat) * std::sin(lon),
          (re * (1.0 - wgs84_e2) + height_m) * std::sin(lat)};
}

LocalFrame::LocalFrame(double lat0_deg, double lon0_deg, double h0_m)
    : lat0_deg_(lat0_deg), lon0_deg_(lon0_deg), h0_m_(h0_m),
      north_m_per_rad_(meridian_radius_m(lat0_deg) + h0_m),
      east_m_per_rad_((transverse_radius_m(lat0_deg) + h0_m) * std::cos(lat0_deg * rad)) {}

Eigen::Vector3d LocalFrame::ned_m(double lat_deg, double lon_deg, double h_m) const {
  return {(lat_deg - lat0_deg_) * rad * north_m_per_rad_,
          (lon_deg - lon0_deg_) * rad * east_m_per_rad_, h0_m_ - h_m};
}

Eigen::Vector3d LocalFrame::geodetic(const Eigen::Vector3d& ned) const {
  return {lat0_deg_ + ned.x() / north_m_per_rad_ / rad, lon0_deg_ + ned.y() / east_m_per_rad_ / rad,
          h0_m_ - ned.z()};
}

}  // namespace bbx::nav
