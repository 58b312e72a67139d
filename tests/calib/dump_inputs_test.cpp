// Mapping of parsed #[f f]# / #[l l]# records onto calib inputs (testdata/dump-full.txt).
#include <gtest/gtest.h>

#include <bbx/calib/dump_inputs.hpp>
#include <bbx/parse/dump.hpp>
#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>

namespace bbx::calib {
namespace {

TEST(DumpInputs, FactoryAndPowerOnRecordsOfTheFullTestDump) {
  const parse::ParseResult r = parse::parse_dump_file(std::string(BBX_TESTDATA_DIR) + "/dump-full.txt");
  ASSERT_TRUE(r.factory.present);
  const FactoryInputs f = factory_inputs(r.factory);
  EXPECT_TRUE(f.missing.empty());
  EXPECT_EQ(f.accel_fs_code, 0);
  ASSERT_TRUE(f.six_point_mps2);
  const double k = imu::standard_gravity_mps2 / 16384.0;
  EXPECT_DOUBLE_EQ(f.six_point_mps2->x_up.x(), 16563.0 * k);
  EXPECT_DOUBLE_EQ(f.six_point_mps2->z_down.z(), -14236.0 * k);
  EXPECT_FALSE(f.six_point_mps2->cross_axes_known);
  ASSERT_TRUE(f.mag_min_max_uT);
  EXPECT_DOUBLE_EQ(f.mag_min_max_uT->min_uT.x(), -215.0 * imu::mag_asa_factor(179) * 0.15);
  EXPECT_DOUBLE_EQ(f.mag_min_max_uT->max_uT.z(), 89.0 * imu::mag_asa_factor(167) * 0.15);
  ASSERT_TRUE(f.imu_self_test);
  EXPECT_EQ(f.imu_self_test->st_code[0], 170);
  EXPECT_DOUBLE_EQ(f.imu_self_test->on_mean_raw[5], 5105.0);
  ASSERT_TRUE(f.mag_self_test);
  EXPECT_DOUBLE_EQ(f.mag_self_test->h_adj_raw[2], -737.0);
  ASSERT_TRUE(f.averages);
  EXPECT_DOUBLE_EQ(f.averages->accel_raw.z(), 18532.0);
  const auto l = poweron_averages(r.poweron);
  ASSERT_TRUE(l);
  EXPECT_EQ(l->accel_fs_code, 2);
  EXPECT_EQ(l->gyro_fs_code, 3);
  EXPECT_DOUBLE_EQ(l->accel_raw.z(), 4633.0);
}

TEST(DumpInputs, MissingSectionIsNamed) {
  const parse::ParseResult r = parse::parse_dump("#[bbx 1]#\n#[end]#\n");
  const FactoryInputs f = factory_inputs(r.factory);
  EXPECT_FALSE(f.six_point_mps2);
  ASSERT_FALSE(f.missing.empty());
  EXPECT_EQ(f.missing.front(), "#[f f]# section");
}

}  // namespace
}  // namespace bbx::calib
