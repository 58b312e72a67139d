// CSV input: raw columns with scale codes, SI columns, errors with line and column.
#include <gtest/gtest.h>

#include <sstream>

#include <bbx/calib/sample_csv.hpp>
#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>

namespace bbx::calib {
namespace {

TEST(SampleCsv, RawColumnsUseTheDatasheetScales) {
  std::istringstream in(
      "# comment\n"
      "t_s,ax_raw,ay_raw,az_raw,gx_raw,gy_raw,gz_raw,mx_raw,my_raw,mz_raw\n"
      "0.00,4096,0,-4096,164,0,-328,100,-200,300\n");
  CsvInputParams p;
  p.accel_fs_code = 2;  // +-8 g: 4096 LSB/g
  p.gyro_fs_code = 3;   // +-2000 dps: 16.4 LSB/dps
  p.mag_asa = {128, 128, 192};  // factor 1, 1, 1.25
  const SampleTable t = read_sample_csv(in, p);
  ASSERT_EQ(t.samples.size(), 1u);
  const auto& s = t.samples[0];
  EXPECT_DOUBLE_EQ(s.accel_mps2.x(), imu::standard_gravity_mps2);
  EXPECT_DOUBLE_EQ(s.accel_mps2.z(), -imu::standard_gravity_mps2);
  EXPECT_NEAR(s.gyro_rads.x(), 10.0 * imu::rad_per_deg, 1e-15);
  EXPECT_NEAR(s.gyro_rads.z(), -20.0 * imu::rad_per_deg, 1e-15);
  EXPECT_NEAR(s.mag_uT.z(), 300.0 * 1.25 * 0.15, 1e-12);
  EXPECT_EQ(s.accel_raw.xyz[0], 4096);
  EXPECT_TRUE(t.accel_from_raw && t.gyro_from_raw && t.mag_from_raw);
}

TEST(SampleCsv, SiColumnsAndErrors) {
  std::istringstream in("ax_mps2,ay_mps2,az_mps2\n0.1,0.2,9.8\n0.1,x,9.8\n");
  try {
    (void)read_sample_csv(in);
    FAIL();
  } catch (const CsvError& e) {
    EXPECT_EQ(e.line(), 3u);
    EXPECT_EQ(e.column(), "ay_mps2");
  }
  std::istringstream ok("ax_mps2,ay_mps2,az_mps2\n0.1,0.2,9.8\n");
  const SampleTable t = read_sample_csv(ok);
  EXPECT_TRUE(t.has_accel);
  EXPECT_FALSE(t.has_gyro);
  EXPECT_DOUBLE_EQ(t.samples[0].accel_mps2.z(), 9.8);
  std::istringstream ragged("ax_raw,ay_raw\n1\n");
  EXPECT_THROW((void)read_sample_csv(ragged), CsvError);
}

}  // namespace
}  // namespace bbx::calib
