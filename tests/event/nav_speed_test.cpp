// The speed seam (bbx/event/nav_speed.hpp, speed_source.hpp): a navigation that cannot be trusted
// never reaches analyze(); the fallback to the GPS speed is said in the limitations.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <bbx/event/nav_speed.hpp>
#include <bbx/event/speed_source.hpp>

namespace {

bbx::nav::NavResult straight_at(double speed_mps, std::size_t samples) {
  bbx::nav::NavResult r;
  for (std::size_t i = 0; i < samples; ++i) {
    bbx::nav::NavSample s;
    s.t_s = 0.01 * static_cast<double>(i);
    s.velocity_ned_mps = Eigen::Vector3d(speed_mps, 0.0, 0.0);
    s.speed_sigma_mps = 0.05;
    r.smoothed.push_back(s);
  }
  return r;
}

TEST(SpeedSource, Names) {
  EXPECT_EQ(bbx::event::speed_source_from_name("nav"), bbx::event::SpeedSource::navigation);
  EXPECT_EQ(bbx::event::speed_source_from_name("gps"), bbx::event::SpeedSource::gps);
  EXPECT_FALSE(bbx::event::speed_source_from_name("GPS"));
  EXPECT_FALSE(bbx::event::speed_source_from_name(""));
  // The CLIs' list is the names the parser takes, nothing more.
  const auto names = bbx::event::speed_source_names();
  EXPECT_EQ(names, (std::vector<std::string>{"nav", "gps"}));
  for (const auto& n : names) EXPECT_TRUE(bbx::event::speed_source_from_name(n)) << n;
}

TEST(CheckedSpeed, AGoodNavigationGivesItsSpeedInKmh) {
  const auto s = bbx::event::checked_speed(straight_at(10.0, 5));
  ASSERT_TRUE(s.problem.empty()) << s.problem;
  ASSERT_EQ(s.series.t_s.size(), 5u);
  EXPECT_NEAR(s.series.speed_kmh[2], 36.0, 1e-9);
  EXPECT_NEAR(s.series.speed_sigma_kmh[2], 0.18, 1e-9);
  EXPECT_TRUE(bbx::event::speed_fallback_limitation(s).empty());
}

TEST(CheckedSpeed, ANonFiniteStateFallsBackAndSaysWhy) {
  auto r = straight_at(10.0, 5);
  r.smoothed[3].velocity_ned_mps.x() = std::numeric_limits<double>::quiet_NaN();
  const auto s = bbx::event::checked_speed(r);
  EXPECT_TRUE(s.series.t_s.empty());
  EXPECT_NE(s.problem.find("non-finite"), std::string::npos);
  EXPECT_NE(bbx::event::speed_fallback_limitation(s).find("1 Hz GPS speed is used"), std::string::npos);
}

TEST(CheckedSpeed, FewerThanTwoStatesFallBack) {
  const auto s = bbx::event::checked_speed(straight_at(10.0, 1));
  EXPECT_TRUE(s.series.t_s.empty());
  EXPECT_FALSE(s.problem.empty());
}

TEST(NavigatedSpeed, AnInvalidMountingFallsBack) {
  bbx::vehicle::Mounting m;
  m.valid = false;
  const auto s = bbx::event::navigated_speed({}, bbx::parse::ParseResult{}, m);
  EXPECT_TRUE(s.series.t_s.empty());
  EXPECT_EQ(s.problem, "no valid mounting");
}

}  // namespace
