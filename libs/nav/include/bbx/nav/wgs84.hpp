#pragma once
// WGS84 ellipsoid facts the navigator needs: normal gravity, radii of curvature, and a local NED
// tangent frame at an origin (docs/nav.md "Earth model"). Formulas: Groves 2013, ch. 2.
#include <Eigen/Core>

namespace bbx::nav {

inline constexpr double wgs84_a_m = 6378137.0;             ///< semi-major axis
inline constexpr double wgs84_e2 = 6.69437999014e-3;       ///< first eccentricity squared
inline constexpr double earth_rate_rads = 7.292115e-5;     ///< WGS84 rotation rate

/// Normal gravity magnitude on/above the ellipsoid: Somigliana's closed formula at the surface,
/// NIMA TR8350.2 (4-1), and its second-order height expansion, NIMA TR8350.2 (4-3).
[[nodiscard]] double normal_gravity_mps2(double lat_deg, double height_m);

/// Meridian (north-south) and transverse (east-west) radii of curvature, Groves2013 (2.105), (2.106).
[[nodiscard]] double meridian_radius_m(double lat_deg);
[[nodiscard]] double transverse_radius_m(double lat_deg);

/// Geodetic (lat, lon, height) to Earth-centred Earth-fixed, Groves2013 (2.112).
[[nodiscard]] Eigen::Vector3d ecef_from_geodetic(double lat_deg, double lon_deg, double height_m);

/// Local tangent NED frame at an origin; small-area (curvilinear) mapping: north = dlat (R_N + h0),
/// east = dlon (R_E + h0) cos lat0, down = h0 - h. Error below 1 mm per km of distance at 10 km.
class LocalFrame {
 public:
  LocalFrame(double lat0_deg, double lon0_deg, double h0_m);
  [[nodiscard]] Eigen::Vector3d ned_m(double lat_deg, double lon_deg, double h_m) const;
  /// Inverse of ned_m: (lat_deg, lon_deg, h_m).
  [[nodiscard]] Eigen::Vector3d geodetic(const Eigen::Vector3d& ned_m) const;
  [[nodiscard]] double lat0_deg() const { return lat0_deg_; }
  [[nodiscard]] double lon0_deg() const { return lon0_deg_; }
  [[nodiscard]] double h0_m() const { return h0_m_; }

 private:
  double lat0_deg_, lon0_deg_, h0_m_;
  double north_m_per_rad_, east_m_per_rad_;
};

}  // namespace bbx::nav
