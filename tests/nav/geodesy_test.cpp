// WGS84 normal gravity and IGRF-13 against published reference values (not against this code).
#include <cmath>

#include <gtest/gtest.h>

#include <bbx/nav/geomagnetic.hpp>
#include <bbx/nav/wgs84.hpp>

namespace {

// NIMA TR8350.2 Table 3.4 / (4-1): normal gravity on the ellipsoid at the equator and the pole.
TEST(Wgs84, NormalGravityEquatorAndPole) {
  EXPECT_NEAR(bbx::nav::normal_gravity_mps2(0.0, 0.0), 9.7803253359, 1e-9);
  EXPECT_NEAR(bbx::nav::normal_gravity_mps2(90.0, 0.0), 9.8321849378, 1e-9);
}

// Free-air gradient near the surface is about -3.086e-6 s^-2 (TR8350.2 (4-3), first-order term).
TEST(Wgs84, FreeAirGradient) {
  const double g0 = bbx::nav::normal_gravity_mps2(-15.79, 0.0);
  const double g1 = bbx::nav::normal_gravity_mps2(-15.79, 1000.0);
  EXPECT_NEAR((g1 - g0) / 1000.0, -3.086e-6, 0.01e-6);
}

TEST(Wgs84, LocalFrameRoundTrip) {
  const bbx::nav::LocalFrame f(-15.7939, -47.8828, 1172.0);
  const Eigen::Vector3d ned = f.ned_m(-15.7839, -47.8728, 1180.0);
  EXPECT_NEAR(ned.x(), 1106.0, 2.0);  // 0.01 deg of latitude ~ 1106 m there
  EXPECT_NEAR(ned.z(), -8.0, 1e-9);
  const Eigen::Vector3d back = f.geodetic(ned);
  EXPECT_NEAR(back.x(), -15.7839, 1e-12);
  EXPECT_NEAR(back.y(), -47.8728, 1e-12);
}

// IGRF-13 yearly series printed for 59.9 N 39.9 E, 0 km (the IAGA igrf13 program's sample output
// reproduced in a public repository's README; values rounded to 0.01 deg / 1 nT there).
TEST(Igrf13, PublishedSampleSeries) {
  struct Row { double year, d, i, h, x, y, z, f; };
  for (const Row r : {Row{2022.5, 14.55, 74.34, 14578, 14111, 3662, 51988, 53993},
                      Row{2024.5, 14.85, 74.42, 14540, 14055, 3726, 52148, 54137}}) {
    const auto m = bbx::nav::igrf13(59.9, 39.9, 0.0, r.year);
    ASSERT_TRUE(m);
    EXPECT_NEAR(m->declination_deg, r.d, 0.011) << r.year;
    EXPECT_NEAR(m->inclination_deg, r.i, 0.011) << r.year;
    EXPECT_NEAR(m->horizontal_nT, r.h, 1.5) << r.year;
    EXPECT_NEAR(m->north_nT, r.x, 1.5) << r.year;
    EXPECT_NEAR(m->east_nT, r.y, 1.5) << r.year;
    EXPECT_NEAR(m->down_nT, r.z, 1.5) << r.year;
    EXPECT_NEAR(m->total_nT, r.f, 1.5) << r.year;
    EXPECT_TRUE(m->within_validity);
  }
}

// docs/scenarios.md "earth": an independent IGRF-13 synthesis (degrees 1-8) for Brasilia at
// 2021.5 gives F = 23.47 uT, D = -21.9 deg, I = -28.8 deg.
TEST(Igrf13, BrasiliaAsDocumented) {
  const auto m = bbx::nav::igrf13(-15.79, -47.88, 1100.0, 2021.5);
  ASSERT_TRUE(m);
  EXPECT_NEAR(m->total_nT / 1000.0, 23.47, 0.05);
  EXPECT_NEAR(m->declination_deg, -21.9, 0.1);
  EXPECT_NEAR(m->inclination_deg, -28.8, 0.1);
}

TEST(Igrf13, RefusesOutsideRange) {
  EXPECT_FALSE(bbx::nav::igrf13(0.0, 0.0, 0.0, 2040.0));
  EXPECT_FALSE(bbx::nav::igrf13(91.0, 0.0, 0.0, 2020.0));
  const auto late = bbx::nav::igrf13(0.0, 0.0, 0.0, 2026.5);
  ASSERT_TRUE(late);
  EXPECT_FALSE(late->within_validity);
}

TEST(DecimalYear, Calendar) {
  EXPECT_DOUBLE_EQ(bbx::nav::decimal_year(2021, 1, 1, 0.0), 2021.0);
  EXPECT_NEAR(bbx::nav::decimal_year(2020, 7, 2, 0.0), 2020.5, 1e-3);  // day 183 of 366
}

}  // namespace
