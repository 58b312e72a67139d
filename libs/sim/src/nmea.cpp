#include <bbx/sim/nmea.hpp>

#include <cmath>

#include <fmt/format.h>

#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>
#include <bbx/sim/trajectory.hpp>

#include "random.hpp"
#include "utc.hpp"

namespace bbx::sim {

namespace {

constexpr double kKnotPerMps = 3600.0 / 1852.0;  // 1 knot = 1852 m/h
constexpr double kWgs84A = 6378137.0;
constexpr double kWgs84E2 = 6.69437999014e-3;
constexpr double kGeoidSeparationM = -11.0;  // approx. EGM96 undulation at Brasilia (GGA field 11)

std::string with_checksum(const std::string& body) {
  return fmt::format("${}*{:02X}\r\n", body, nmea_checksum(body));
}

/// ddmm.mmmmm / dddmm.mmmmm plus hemisphere letter.
std::string coordinate(double deg, bool latitude) {
  const char hemi = latitude ? (deg < 0 ? 'S' : 'N') : (deg < 0 ? 'W' : 'E');
  const double a = std::abs(deg);
  auto whole = static_cast<int>(std::floor(a));
  double minutes = (a - whole) * 60.0;
  if (std::round(minutes * 1e5) >= 6e6) {  // rounding carried into the next degree
    minutes = 0.0;
    ++whole;
  }
  return latitude ? fmt::format("{:02d}{:08.5f},{}", whole, minutes, hemi)
                  : fmt::format("{:03d}{:08.5f},{}", whole, minutes, hemi);
}

}  // namespace

std::uint8_t nmea_checksum(std::string_view body) {
  std::uint8_t c = 0;
  for (const char ch : body) c = static_cast<std::uint8_t>(c ^ static_cast<std::uint8_t>(ch));
  return c;
}

std::vector<NmeaSentence> generate_nmea(const Scenario& scenario, const Trajectory& trajectory,
                                        std::uint64_t seed) {
  std::vector<NmeaSentence> out;
  const GpsParams& g = scenario.gps;
  if (!g.enabled) return out;
  const std::int64_t utc0 = detail::parse_utc(g.utc_start).value_or(0);
  detail::Rng rng(seed, detail::Stream::gps);
  const double period = 1.0 / g.rate_hz;
  const double phi = std::exp(-period / std::max(g.position_correlation_s, 1e-9));
  const double drive = std::sqrt(std::max(0.0, 1.0 - phi * phi));
  Eigen::Vector3d err(g.horizontal_sigma_m * rng.normal(), g.horizontal_sigma_m * rng.normal(),
                      g.vertical_sigma_m * rng.normal());
  const double lat0 = g.origin_lat_deg * bbx::imu::rad_per_deg;
  const double s2 = std::sin(lat0) * std::sin(lat0);
  const double meridian = kWgs84A * (1.0 - kWgs84E2) / std::pow(1.0 - kWgs84E2 * s2, 1.5);
  const double normal = kWgs84A / std::sqrt(1.0 - kWgs84E2 * s2);
  double course_deg = 0.0;
  const double byte_s = 10.0 / static_cast<double>(g.baud);
  const auto epochs = static_cast<std::int64_t>(std::floor(trajectory.duration_s() * g.rate_hz + 1e-9));
  for (std::int64_t n = 0; n <= epochs; ++n) {
    const double t = static_cast<double>(n) * period;
    if (n > 0) {
      err.x() = phi * err.x() + drive * g.horizontal_sigma_m * rng.normal();
      err.y() = phi * err.y() + drive * g.horizontal_sigma_m * rng.normal();
      err.z() = phi * err.z() + drive * g.vertical_sigma_m * rng.normal();
    }
    const double speed_noise = g.speed_sigma_mps * rng.normal();
    // Drawn only when on, so the other scenarios' noise sequences stay as they were.
    Eigen::Vector2d doppler = Eigen::Vector2d::Zero();
    if (g.velocity_sigma_mps > 0.0) {
      doppler.x() = g.velocity_sigma_mps * rng.normal();  // two statements: a fixed draw order
      doppler.y() = g.velocity_sigma_mps * rng.normal();
    }
    bool fix = true;
    for (const FixLoss& f : g.fix_loss) {
      if (t >= f.t_start_s && t < f.t_end_s) fix = false;
    }
    const TruthState s = trajectory.at(t);
    // UTC of the epoch, centiseconds.
    const auto cs_total = static_cast<std::int64_t>(std::llround(t * 100.0)) + utc0 * 100;
    const std::int64_t day = cs_total / 8640000;
    const std::int64_t cs_day = cs_total % 8640000;
    const detail::Civil date = detail::civil_from_days(day);
    const std::string hms = fmt::format("{:02d}{:02d}{:02d}.{:02d}", cs_day / 360000,
                                        (cs_day / 6000) % 60, (cs_day / 100) % 60, cs_day % 100);
    const std::string dmy = fmt::format("{:02d}{:02d}{:02d}", date.day, date.month, date.year % 100);
    std::vector<std::string> bodies;
    if (fix) {
      const Eigen::Vector3d p = s.position_ned_m + err;
      const double lat = g.origin_lat_deg + p.x() / meridian / bbx::imu::rad_per_deg;
      const double lon = g.origin_lon_deg + p.y() / (normal * std::cos(lat0)) / bbx::imu::rad_per_deg;
      const double alt = g.origin_alt_m - p.z();
      const Eigen::Vector2d v_h = s.velocity_ned_mps.head<2>() + doppler;
      const double ground = v_h.norm();
      const double speed = std::max(0.0, ground + speed_noise);
      if (ground > 0.5) {  // receivers hold the last course when (nearly) stopped
        course_deg = std::atan2(v_h.y(), v_h.x()) / bbx::imu::rad_per_deg;
        if (course_deg < 0.0) course_deg += 360.0;
      }
      const std::string lat_s = coordinate(lat, true);
      const std::string lon_s = coordinate(lon, false);
      bodies.push_back(fmt::format("GPRMC,{},A,{},{},{:.3f},{:.2f},{},,,A", hms, lat_s, lon_s,
                                   speed * kKnotPerMps, course_deg, dmy));
      bodies.push_back(fmt::format("GPGGA,{},{},{},1,{:02d},{:.1f},{:.1f},M,{:.1f},M,,", hms, lat_s,
                                   lon_s, g.satellites, g.hdop, alt, kGeoidSeparationM));
      std::string prns;
      for (int i = 0; i < 12; ++i) {
        prns += i < g.satellites ? fmt::format("{:02d},", 2 + 3 * i) : std::string(",");
      }
      bodies.push_back(fmt::format("GPGSA,A,3,{}{:.1f},{:.1f},{:.1f}", prns, g.pdop, g.hdop, g.vdop));
      bodies.push_back(fmt::format("GPVTG,{:.2f},T,,M,{:.3f},N,{:.3f},K,A", course_deg,
                                   speed * kKnotPerMps, speed * 3.6));
    } else {
      bodies.push_back(fmt::format("GPRMC,{},V,,,,,,,{},,,N", hms, dmy));
      bodies.push_back(fmt::format("GPGGA,{},,,,,0,00,99.9,,M,,M,,", hms));
      bodies.push_back("GPGSA,A,1,,,,,,,,,,,,,99.9,99.9,99.9");
      bodies.push_back("GPVTG,,T,,M,,N,,K,N");
    }
    double tx = t + g.latency_s;
    for (const std::string& b : bodies) {
      NmeaSentence ns;
      ns.t_s = tx;
      ns.t_epoch_s = t;
      ns.text = with_checksum(b);
      tx += static_cast<double>(ns.text.size()) * byte_s;
      out.push_back(std::move(ns));
    }
  }
  return out;
}

}  // namespace bbx::sim
