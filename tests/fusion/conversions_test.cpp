// Euler conversion (x-io quatern2euler(quaternConj(q))), quaternion helpers and axis alignment,
// against hand-built rotations (thesis 2.26 matrices) and the thesis's alignment list.
#include <cmath>

#include <gtest/gtest.h>

#include <bbx/fusion/euler.hpp>
#include <bbx/fusion/quaternion.hpp>
#include <bbx/fusion/remap.hpp>

namespace {

constexpr double pi = 3.14159265358979323846;
double rad(double deg) { return deg * pi / 180.0; }

// thesis 2.26, written out here (not via Eigen's AngleAxis).
Eigen::Matrix3d rx(double a) {
  Eigen::Matrix3d m;
  m << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return m;
}
Eigen::Matrix3d ry(double a) {
  Eigen::Matrix3d m;
  m << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return m;
}
Eigen::Matrix3d rz(double a) {
  Eigen::Matrix3d m;
  m << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return m;
}

struct EulerCase {
  const char* name;
  double roll_deg, pitch_deg, yaw_deg;
};

class EulerTable : public ::testing::TestWithParam<EulerCase> {};

TEST_P(EulerTable, RecoversAnglesOfRzRyRx) {
  const auto& c = GetParam();
  const Eigen::Matrix3d r = rz(rad(c.yaw_deg)) * ry(rad(c.pitch_deg)) * rx(rad(c.roll_deg));
  const Eigen::Quaterniond q(r);
  const auto e = bbx::fusion::euler_zyx_deg(q);
  EXPECT_NEAR(e.roll_deg, c.roll_deg, 1e-9) << c.name;
  EXPECT_NEAR(e.pitch_deg, c.pitch_deg, 1e-9) << c.name;
  EXPECT_NEAR(e.yaw_deg, c.yaw_deg, 1e-9) << c.name;
  // The quaternion's sign does not matter.
  const auto e_neg = bbx::fusion::euler_zyx_deg(Eigen::Quaterniond(-q.w(), -q.x(), -q.y(), -q.z()));
  EXPECT_NEAR(e_neg.yaw_deg, e.yaw_deg, 1e-12);
  // Inverse conversion gives the same rotation.
  const auto q_back = bbx::fusion::quaternion_from_euler_zyx_deg({c.roll_deg, c.pitch_deg, c.yaw_deg});
  EXPECT_GE(q_back.w(), 0.0);
  EXPECT_NEAR(q_back.angularDistance(q), 0.0, 1e-12) << c.name;
}

INSTANTIATE_TEST_SUITE_P(
    Angles, EulerTable,
    ::testing::Values(EulerCase{"zero", 0, 0, 0}, EulerCase{"roll30", 30, 0, 0},
                      EulerCase{"pitch_minus20", 0, -20, 0}, EulerCase{"yaw90", 0, 0, 90},
                      EulerCase{"yaw_minus135", 0, 0, -135},
                      EulerCase{"compound", 20, -10, 40},
                      EulerCase{"compound_large", -170, 80, 179.5},
                      EulerCase{"pitch89_99", 10, 89.99, -30}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(Euler, KnownQuaternions) {
  const double s = std::sqrt(0.5);
  // 90 deg about nwu z (counter-clockwise seen from above): yaw +90.
  auto e = bbx::fusion::euler_zyx_deg(bbx::fusion::from_wxyz(s, 0, 0, s));
  EXPECT_NEAR(e.yaw_deg, 90.0, 1e-12);
  EXPECT_NEAR(e.roll_deg, 0.0, 1e-12);
  // 180 deg about x.
  e = bbx::fusion::euler_zyx_deg(bbx::fusion::from_wxyz(0, 1, 0, 0));
  EXPECT_NEAR(std::abs(e.roll_deg), 180.0, 1e-12);
  // Gimbal lock: exactly 90 deg pitch stays finite (R31 clamped).
  e = bbx::fusion::euler_zyx_deg(bbx::fusion::from_wxyz(s, 0, s, 0));
  EXPECT_NEAR(e.pitch_deg, 90.0, 1e-6);
  EXPECT_TRUE(std::isfinite(e.roll_deg) && std::isfinite(e.yaw_deg));
  // Slightly non-unit input whose R31 exceeds 1 through rounding stays finite.
  e = bbx::fusion::euler_zyx_deg(bbx::fusion::from_wxyz(s * (1 + 1e-15), 0, -s * (1 + 1e-15), 0));
  EXPECT_TRUE(std::isfinite(e.pitch_deg));
}

TEST(Quaternion, WxyzOrder) {
  const auto q = bbx::fusion::from_wxyz({0.1, 0.2, 0.3, 0.4});
  EXPECT_EQ(q.w(), 0.1);
  EXPECT_EQ(q.x(), 0.2);
  EXPECT_EQ(q.y(), 0.3);
  EXPECT_EQ(q.z(), 0.4);
  const auto a = bbx::fusion::to_wxyz(q);
  EXPECT_EQ(a, (std::array<double, 4>{0.1, 0.2, 0.3, 0.4}));
}

// Thesis 4.3.1: ax'=-ax, ay'=-ay, az'=az, gx'=-gx, gy'=-gy, gz'=gz, hx'=-hy, hy'=-hx, hz'=-hz.
TEST(Alignment, SeedIsTheThesisList) {
  const auto a = bbx::fusion::Alignment::seed();
  EXPECT_TRUE(a.validate().empty());
  const Eigen::Vector3d v(1.5, -2.25, 3.0), h(4.0, 5.0, -6.5);
  EXPECT_EQ(a.f_from_mpu * v, Eigen::Vector3d(-1.5, 2.25, 3.0));
  EXPECT_EQ(a.f_from_mag * h, Eigen::Vector3d(-5.0, -4.0, 6.5));
}

TEST(Alignment, Ak8963AxesAndGeneralMatrix) {
  // x_mag = y_mpu, y_mag = x_mpu, z_mag = -z_mpu (conventions.md "Sensor frames").
  const Eigen::Matrix3d m = bbx::fusion::mpu_from_mag();
  EXPECT_EQ(m * Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY());
  EXPECT_EQ(m * Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX());
  EXPECT_EQ(m * Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ());
  const auto none = bbx::fusion::Alignment::none();
  EXPECT_EQ(none.f_from_mpu, Eigen::Matrix3d::Identity());
  EXPECT_EQ(none.f_from_mag, Eigen::Matrix3d::Identity());
  const Eigen::Matrix3d r = rz(rad(30)) * rx(rad(-50));
  const auto g = bbx::fusion::Alignment::from_f_from_mpu(r);
  EXPECT_TRUE(g.validate().empty());
  EXPECT_TRUE(g.f_from_mag.isApprox(r * m, 1e-15));
}

TEST(Alignment, RejectsNonRotations) {
  using bbx::fusion::Alignment;
  EXPECT_FALSE(Alignment::from_f_from_mpu(Eigen::Vector3d(-1, 1, 1).asDiagonal()).validate().empty());
  EXPECT_FALSE(Alignment::from_f_from_mpu(2.0 * Eigen::Matrix3d::Identity()).validate().empty());
  Eigen::Matrix3d nan = Eigen::Matrix3d::Identity();
  nan(1, 2) = std::nan("");
  EXPECT_FALSE(Alignment::from_f_from_mpu(nan).validate().empty());
}

}  // namespace
