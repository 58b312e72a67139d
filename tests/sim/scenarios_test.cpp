// The bundled scenarios (testdata/scenarios) load, run, and their truth matches their description
// (acceptance 3).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include <gtest/gtest.h>

#include <bbx/sim/scenario_builders.hpp>
#include <bbx/sim/offline_run.hpp>
#include <bbx/sim/trajectory.hpp>

#include "test_support.hpp"

namespace bbx::sim {
namespace {

using test::kDeg;

TEST(Scenarios, AllBundledFilesLoadAndRoundTripThroughJson) {
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(BBX_SCENARIO_DIR)) {
    if (entry.path().extension() != ".json") continue;
    const Scenario s = load_scenario_file(entry.path());
    EXPECT_TRUE(s.validate().empty()) << entry.path();
    const std::string once = scenario_to_json(s);
    EXPECT_EQ(scenario_to_json(parse_scenario_json(once)), once) << entry.path();
    ++n;
  }
  EXPECT_GE(n, 12);  // 7 original + 5 crash scenarios of issue 11 (other issues add more)
}

TEST(Scenarios, JsonErrorsNameTheField) {
  try {
    (void)parse_scenario_json(R"({"segments": [{"type": "pose", "duration_s": 1, "headng_deg": 3}]})");
    FAIL() << "typo accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.path(), "/segments/0/headng_deg");
  }
  try {
    (void)parse_scenario_json(R"({"sensor": {"accel_fs_code": 5}, "segments": [{"type": "pose"}]})");
    FAIL() << "bad FS accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.path(), "/sensor/accel_fs_code");
  }
  try {
    (void)parse_scenario_json(R"({"segments": [{"type": "drive", "duration_s": 5}, {"type": "pose"}]})");
    (void)Trajectory(parse_scenario_json(R"({"segments": [{"type": "drive", "duration_s": 5}, {"type": "pose"}]})"));
    FAIL() << "pose while moving accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.path(), "/segments/1");
  }
}

TEST(Scenarios, Simulation1HeadingsAreWestNorthEastWestNorthWest) {
  const Scenario s = test::bundled("simulation_1");
  const Trajectory traj(s);
  EXPECT_NEAR(traj.duration_s(), 120.0, 1e-12);
  const double expected[] = {-90, 0, 90, -90, 0, -90};
  for (int i = 0; i < 6; ++i) {
    for (double dt : {3.0, 10.0, 19.99}) {  // the hold part of each 20 s segment
      const TruthState t = traj.at(20.0 * i + dt);
      EXPECT_NEAR(test::wrap_deg(t.heading_deg - expected[i]), 0.0, 1e-9) << i;
      EXPECT_NEAR(t.pitch_deg, 0.0, 1e-9);
      EXPECT_NEAR(t.roll_deg, 0.0, 1e-9);
      // The box's -x MPU axis points along the heading (thesis 4.3.1).
      const Eigen::Vector3d fwd = t.ned_from_mpu * Eigen::Vector3d(-1.0, 0.0, 0.0);
      EXPECT_NEAR(fwd.x(), std::cos(expected[i] * kDeg), 1e-9);
      EXPECT_NEAR(fwd.y(), std::sin(expected[i] * kDeg), 1e-9);
    }
  }
}

TEST(Scenarios, Simulation2FastBurstsBetweenNorthRests) {
  const Scenario s = test::bundled("simulation_2");
  const Trajectory traj(s);
  EXPECT_NEAR(traj.duration_s(), 90.0, 1e-12);
  const double bursts[][2] = {{0, 20}, {40, 60}, {80, 85}};
  const double rests[][2] = {{20, 40}, {60, 80}, {85, 90}};
  for (const auto& r : rests) {
    for (double t = r[0]; t <= r[1]; t += 0.5) {
      const TruthState x = traj.at(t);
      EXPECT_NEAR(test::wrap_deg(x.heading_deg), 0.0, 1e-6) << t;
      EXPECT_NEAR(x.pitch_deg, 0.0, 1e-6);
      EXPECT_NEAR(x.roll_deg, 0.0, 1e-6);
      EXPECT_LT(x.gyro_in_mpu_rads.norm(), 1e-9);
    }
  }
  for (const auto& b : bursts) {
    double sum2 = 0.0, max_tilt = 0.0;
    int n = 0;
    for (double t = b[0]; t < b[1]; t += 0.01, ++n) {
      const TruthState x = traj.at(t);
      sum2 += x.gyro_in_mpu_rads.squaredNorm();
      max_tilt = std::max(max_tilt, std::abs(x.roll_deg) + std::abs(x.pitch_deg));
    }
    const double rms_dps = std::sqrt(sum2 / n) / kDeg;
    std::printf("[ sim2 ] burst %.0f-%.0f s: rms rate %.1f dps, max |roll|+|pitch| %.1f deg\n", b[0],
                b[1], rms_dps, max_tilt);
    EXPECT_GT(rms_dps, 80.0);  // "rapid": the thesis shook the box by hand
    EXPECT_GT(max_tilt, 30.0);  // disordered: not a yaw-only rotation
  }
}

TEST(Scenarios, FactoryCalibrationPosesButtonsAndSphereCoverage) {
  const Scenario s = test::bundled("factory_calibration");
  const Trajectory traj(s);
  const double g = s.earth.gravity_mps2;
  // Poses x_up ... z_down, holds from 30 + 11 i + 3 to 30 + 11 (i + 1).
  const int axis[] = {0, 0, 1, 1, 2, 2};
  const double sign[] = {1, -1, 1, -1, 1, -1};
  for (int i = 0; i < 6; ++i) {
    const TruthState t = traj.at(30.0 + 11.0 * i + 7.0);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(t.accel_in_mpu_mps2(k), k == axis[i] ? sign[i] * g : 0.0, 1e-9) << i;
    }
  }
  for (const ScenarioEvent& e : s.events) {
    if (e.kind != EventKind::button || e.t_s > 96.0) continue;  // six-point presses
    const TruthState t = traj.at(e.t_s);
    EXPECT_LT(t.gyro_in_mpu_rads.norm() + t.velocity_ned_mps.norm(), 1e-9) << e.t_s;
  }
  // Tumble (96 s .. 216 s): the field direction in the AK8963 frame reaches every octant and
  // within 25 deg of each of the six axis directions (measured worst gap over the sphere: ~20 deg).
  int octants = 0;
  double best[6] = {-1, -1, -1, -1, -1, -1};
  for (double t = 96.0; t < 216.0; t += 0.01) {
    const Eigen::Vector3d m = traj.at(t).mag_in_mag_uT.normalized();
    octants |= 1 << ((m.x() > 0) + 2 * (m.y() > 0) + 4 * (m.z() > 0));
    for (int k = 0; k < 3; ++k) {
      best[2 * k] = std::max(best[2 * k], m(k));
      best[2 * k + 1] = std::max(best[2 * k + 1], -m(k));
    }
  }
  EXPECT_EQ(octants, 0xFF);
  for (double b : best) EXPECT_GT(b, std::cos(25.0 * kDeg));
}

/// delta-V from the specific force truth alone: integrate R f + g over the pulse (trapezoid, 10 kHz).
Eigen::Vector3d integrated_delta_v(const Trajectory& traj, const CrashTruth& c, const Eigen::Vector3d& g) {
  Eigen::Vector3d dv = Eigen::Vector3d::Zero();
  const double h = 1e-4;
  auto acc = [&](double t) {
    const TruthState x = traj.at(t);
    return Eigen::Vector3d(x.ned_from_mpu * x.accel_in_mpu_mps2 + g);
  };
  for (double t = c.t0_s; t < c.t0_s + c.duration_s - 1e-12; t += h) dv += 0.5 * h * (acc(t) + acc(t + h));
  return dv;
}

struct CrashCase {
  const char* name;
  double delta_v_kmh;
  Eigen::Vector3d body_direction;
};

TEST(Scenarios, CrashDeltaVWithin1PercentOfItsParameter) {
  for (const CrashCase& cc : {CrashCase{"city_drive_frontal_crash", 50.0, {-1, 0, 0}},
                              CrashCase{"side_impact", 20.0, {0, 1, 0}},
                              CrashCase{"rollover", 15.0, {0, -1, 0}}}) {
    const Scenario s = test::bundled(cc.name);
    const Trajectory traj(s);
    ASSERT_EQ(traj.crashes().size(), 1u);
    const CrashTruth& c = traj.crashes().front();
    const Eigen::Vector3d g(0.0, 0.0, s.earth.gravity_mps2);
    const Eigen::Vector3d dv = integrated_delta_v(traj, c, g);
    const double dv_kmh = dv.norm() * 3.6;
    const Eigen::Vector3d dir_body = traj.at(c.t0_s).ned_from_body.conjugate() * dv.normalized();
    std::printf("[ crash ] %s: integrated delta-V %.4f km/h (parameter %.1f), body direction "
                "%.3f %.3f %.3f, peak %.2f g\n", cc.name, dv_kmh, cc.delta_v_kmh, dir_body.x(),
                dir_body.y(), dir_body.z(), c.peak_mps2 / 9.80665);
    EXPECT_NEAR(dv_kmh, cc.delta_v_kmh, 0.01 * cc.delta_v_kmh);
    EXPECT_LT((dir_body - cc.body_direction).norm(), 0.01);
    EXPECT_NEAR(traj.at(traj.duration_s()).speed_mps, 0.0, 1e-9);  // ends at rest
  }
  // Frontal barrier at 50 km/h: speed before the pulse is 50 km/h, pulse peak 2 dV / T.
  const Trajectory city(test::bundled("city_drive_frontal_crash"));
  const CrashTruth& c = city.crashes().front();
  EXPECT_NEAR(city.at(c.t0_s).speed_mps * 3.6, 50.0, 1e-9);
  EXPECT_NEAR(c.peak_mps2, 2.0 * (50.0 / 3.6) / 0.12, 1e-9);
  EXPECT_NEAR(test::wrap_deg(city.at(c.t0_s).heading_deg), 90.0, 1e-9);  // 30 + 90 - 30
}

TEST(Scenarios, RecordedAndObliquePulsesKeepTheirDeltaV) {
  // Recorded triangle (any unit, scaled) at PDOF 45 deg with a delta-V parameter, and a half-sine
  // given by its peak: delta-V = 2 peak T / pi.
  for (int variant = 0; variant < 2; ++variant) {
    Scenario s;
    s.gps.enabled = false;
    DriveSegment d;
    d.duration_s = 8.0;
    d.speed_end_kmh = 60.0;
    s.segments.emplace_back(d);
    CrashSegment c;
    if (variant == 0) {
      c.shape = PulseShape::recorded;
      c.recorded = {{0.0, 0.0}, {0.03, 7.0}, {0.05, 10.0}, {0.11, 0.0}};
      c.delta_v_kmh = 32.0;
      c.pdof_deg = 45.0;
    } else {
      c.shape = PulseShape::half_sine;
      c.duration_s = 0.09;
      c.peak_g = 12.0;
    }
    s.segments.emplace_back(c);
    const Trajectory traj(s);
    const CrashTruth& ct = traj.crashes().front();
    const Eigen::Vector3d dv = integrated_delta_v(traj, ct, Eigen::Vector3d(0, 0, s.earth.gravity_mps2));
    const double expected = variant == 0 ? 32.0 / 3.6 : 2.0 * 12.0 * 9.80665 * 0.09 / std::numbers::pi;
    EXPECT_NEAR(dv.norm(), expected, 0.01 * expected) << variant;
    if (variant == 0) {
      const Eigen::Vector3d dir = traj.at(ct.t0_s).ned_from_body.conjugate() * dv.normalized();
      EXPECT_NEAR(dir.x(), -std::sqrt(0.5), 0.01);
      EXPECT_NEAR(dir.y(), -std::sqrt(0.5), 0.01);
      EXPECT_NEAR(ct.duration_s, 0.11, 1e-12);
    }
  }
}

TEST(Scenarios, RolloverIsOneFullRollAndSideImpactYaws) {
  const Trajectory roll(test::bundled("rollover"));
  const CrashTruth& c = roll.crashes().front();
  double angle = 0.0;
  const double h = 1e-3;
  for (double t = c.t0_s; t < c.t0_s + 2.0; t += h) {  // body x = -MPU x (thesis mounting)
    angle += 0.5 * h * (-roll.at(t).gyro_in_mpu_rads.x() - roll.at(t + h).gyro_in_mpu_rads.x());
  }
  std::printf("[ rollover ] integrated roll %.4f deg\n", angle / kDeg);
  EXPECT_NEAR(angle / kDeg, 360.0, 0.01);
  EXPECT_NEAR(roll.at(roll.duration_s()).roll_deg, 0.0, 1e-6);  // upright again
  const Scenario side = test::bundled("side_impact");
  const Trajectory st(side);
  const CrashTruth& sc = st.crashes().front();
  EXPECT_NEAR(test::wrap_deg(st.at(sc.t0_s + 0.6).heading_deg - 90.0), 25.0, 1e-9);
}

TEST(Scenarios, CityDriveSaturatesAt8gAndStaticCaptureHas1000Samples) {
  const SimResult r = simulate(test::bundled("city_drive_frontal_crash"), 7);
  int saturated = 0;
  for (const auto& smp : r.samples) saturated += (smp.flags & bbx::imu::flag_accel_saturated) ? 1 : 0;
  EXPECT_GT(saturated, 0);  // 23.6 g peak against +-8 g
  EXPECT_EQ(simulate(test::bundled("static_gyro_1000"), 3).samples.size(), 1000u);
}

TEST(Scenarios, BuildersMakeWhatTheySay) {
  const SimResult st = simulate(static_capture(1000, 0, 0), 1);
  EXPECT_EQ(st.samples.size(), 1100u);  // 1 s settle (100 samples) + 1000 samples
  const Trajectory cap(mag_tumble(3000, 60.0));
  const Eigen::Vector3d m_ned = Scenario{}.earth.field_ned_uT().normalized();
  double max_angle = 0.0;
  for (double t = 0.0; t < cap.duration_s(); t += 0.01) {
    const TruthState x = cap.at(t);
    const Eigen::Vector3d m_body = x.ned_from_body.conjugate() * m_ned;
    max_angle = std::max(max_angle, std::acos(std::clamp(m_body.z(), -1.0, 1.0)) / kDeg);
  }
  EXPECT_NEAR(max_angle, 60.0, 0.5);  // a 60-degree cap around body z
  const Trajectory car(car_like(300.0));
  double max_tilt = 0.0, h_min = 1e9, h_max = -1e9;
  for (double t = 0.0; t < car.duration_s(); t += 0.1) {
    const TruthState x = car.at(t);
    max_tilt = std::max({max_tilt, std::abs(x.pitch_deg), std::abs(x.roll_deg)});
    h_min = std::min(h_min, x.heading_deg);
    h_max = std::max(h_max, x.heading_deg);
  }
  EXPECT_LE(max_tilt, 3.0 + 1e-9);
  EXPECT_GT(h_max - h_min, 300.0);  // all headings
  const Trajectory six(six_point_poses(0));
  EXPECT_EQ(six_point_poses(0).events.size(), 6u);
}

}  // namespace
}  // namespace bbx::sim
