// GPS NMEA output: checksums, fields from truth, fix loss, UTC rollover.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>

#include <bbx/sim/nmea.hpp>
#include <bbx/sim/trajectory.hpp>

#include "test_support.hpp"

namespace bbx::sim {
namespace {

std::vector<std::string> fields(const std::string& sentence) {
  const std::string body = sentence.substr(1, sentence.find('*') - 1);
  std::vector<std::string> out;
  std::stringstream ss(body);
  std::string f;
  while (std::getline(ss, f, ',')) out.push_back(f);
  if (!body.empty() && body.back() == ',') out.emplace_back();
  return out;
}

TEST(Nmea, ChecksumOfAWellKnownSentence) {
  // Widely published NMEA 0183 GGA example with checksum 47.
  EXPECT_EQ(nmea_checksum("GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,"), 0x47);
}

TEST(Nmea, EverySentenceIsWellFormedWithAValidChecksum) {
  const Scenario s = test::bundled("city_drive_frontal_crash");
  const Trajectory traj(s);
  const std::vector<NmeaSentence> out = generate_nmea(s, traj, 7);
  ASSERT_EQ(out.size(), 4u * 72u);
  double last = -1.0;
  for (const NmeaSentence& n : out) {
    ASSERT_EQ(n.text.front(), '$');
    ASSERT_EQ(n.text.substr(n.text.size() - 2), "\r\n");
    const auto star = n.text.find('*');
    std::uint8_t x = 0;
    for (std::size_t i = 1; i < star; ++i) x = static_cast<std::uint8_t>(x ^ n.text[i]);
    EXPECT_EQ(std::stoi(n.text.substr(star + 1, 2), nullptr, 16), x) << n.text;
    EXPECT_GT(n.t_s, last);  // UART bytes go out in order
    last = n.t_s;
    EXPECT_LE(n.text.size(), 82u);  // NMEA 0183 maximum sentence length
  }
}

TEST(Nmea, FixLossAndPositionSpeedFromTruth) {
  Scenario s = test::bundled("city_drive_frontal_crash");
  s.gps.horizontal_sigma_m = 0.0;
  s.gps.vertical_sigma_m = 0.0;
  s.gps.speed_sigma_mps = 0.0;
  const Trajectory traj(s);
  const std::vector<NmeaSentence> out = generate_nmea(s, traj, 7);
  for (const NmeaSentence& n : out) {
    if (n.text.rfind("$GPRMC", 0) != 0) continue;
    const auto f = fields(n.text);
    const bool lost = n.t_epoch_s >= 40.0 && n.t_epoch_s < 45.0;
    EXPECT_EQ(f[2], lost ? "V" : "A") << n.t_epoch_s;
    if (lost) continue;
    const TruthState t = traj.at(n.t_epoch_s);
    const double lat = -(std::stod(f[3].substr(0, 2)) + std::stod(f[3].substr(2)) / 60.0);
    const double lon = -(std::stod(f[5].substr(0, 3)) + std::stod(f[5].substr(3)) / 60.0);
    // Local WGS84 radii at the origin (independent small-area approximation).
    const double north_m = (lat - s.gps.origin_lat_deg) * 110700.0;  // ~m per deg latitude at -15.8
    const double east_m = (lon - s.gps.origin_lon_deg) * 107130.0;   // ~m per deg longitude
    EXPECT_NEAR(north_m, t.position_ned_m.x(), 0.01 * std::abs(t.position_ned_m.x()) + 0.05);
    EXPECT_NEAR(east_m, t.position_ned_m.y(), 0.01 * std::abs(t.position_ned_m.y()) + 0.05);
    const double speed_mps = std::stod(f[7]) * 1852.0 / 3600.0;
    EXPECT_NEAR(speed_mps, std::hypot(t.velocity_ned_mps.x(), t.velocity_ned_mps.y()), 1e-3);
  }
}

// Doppler noise of sigma per NED axis: the speed error and the across-track error
// (speed x course error) each have sigma; the along-track and across-track errors are
// uncorrelated. 10 noise seeds, epochs above 5 m/s.
TEST(Nmea, DopplerVelocityNoiseReachesSpeedAndCourse) {
  Scenario s = test::bundled("city_drive_frontal_crash");
  s.gps.horizontal_sigma_m = 0.0;
  s.gps.vertical_sigma_m = 0.0;
  s.gps.speed_sigma_mps = 0.0;
  s.gps.velocity_sigma_mps = 0.2;
  const Trajectory traj(s);
  double along2 = 0.0, across2 = 0.0, cross = 0.0;
  int n_epochs = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    for (const NmeaSentence& n : generate_nmea(s, traj, seed)) {
      if (n.text.rfind("$GPRMC", 0) != 0) continue;
      const auto f = fields(n.text);
      if (f[2] != "A") continue;
      const TruthState t = traj.at(n.t_epoch_s);
      const double ground = t.velocity_ned_mps.head<2>().norm();
      if (ground < 5.0) continue;
      const double along = std::stod(f[7]) * 1852.0 / 3600.0 - ground;
      double dc = std::stod(f[8]) * std::numbers::pi / 180.0 - std::atan2(t.velocity_ned_mps.y(), t.velocity_ned_mps.x());
      dc = std::remainder(dc, 2.0 * std::numbers::pi);
      const double across = ground * dc;
      along2 += along * along;
      across2 += across * across;
      cross += along * across;
      ++n_epochs;
    }
  }
  ASSERT_GT(n_epochs, 300);
  const double k = n_epochs;
  EXPECT_NEAR(std::sqrt(along2 / k), 0.2, 0.03);
  EXPECT_NEAR(std::sqrt(across2 / k), 0.2, 0.03);
  EXPECT_NEAR(cross / k / 0.04, 0.0, 0.15);  // correlation coefficient
}

TEST(Nmea, UtcDateRollsOverAtMidnight) {
  Scenario s = test::bundled("side_impact");
  s.gps.utc_start = "2021-12-31T23:59:58Z";
  const Trajectory traj(s);
  const std::vector<NmeaSentence> out = generate_nmea(s, traj, 1);
  const auto f0 = fields(out[0].text);
  EXPECT_EQ(f0[1], "235958.00");
  EXPECT_EQ(f0[9], "311221");
  const auto f2 = fields(out[8].text);  // epoch 2: RMC
  EXPECT_EQ(f2[1], "000000.00");
  EXPECT_EQ(f2[9], "010122");
}

}  // namespace
}  // namespace bbx::sim
