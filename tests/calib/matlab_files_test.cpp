// Import/export of the thesis's MATLAB calibration files (Appendix A formats).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <bbx/calib/imu_model.hpp>
#include <bbx/calib/matlab_files.hpp>
#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>

namespace bbx::calib {
namespace {

constexpr double g0 = imu::standard_gravity_mps2;

// Export writes round-trip-exact digits (not MATLAB's 6 decimals): compare the numbers, each to
// 1e-9 relative (issue 9: export -> import exact to 1e-9).
void expect_same_numbers(const std::string& got, const std::string& want) {
  std::istringstream g(got), w(want);
  double x = 0.0, y = 0.0;
  int n = 0;
  while (w >> y) {
    ASSERT_TRUE(g >> x) << "missing number " << n;
    EXPECT_NEAR(x, y, 1e-9 * std::abs(y)) << "number " << n;
    ++n;
  }
  EXPECT_FALSE(g >> x) << "extra numbers";
}

TEST(MatlabFiles, CalibAcelThesisValues) {
  // thesis 4.2 written by the six-point script: offsets in counts, scale 1/16384 per count (+-2 g).
  std::istringstream in("179.260000\n321.780000\n2148.340000\n0.000061\n0.000061\n0.000061\n");
  const AccelCalibration c = import_calib_acel(in);
  EXPECT_NEAR(c.offset_mps2.x(), 179.26 / 16384.0 * g0, 1e-12);
  EXPECT_NEAR(c.offset_mps2.z(), 2148.34 / 16384.0 * g0, 1e-12);
  EXPECT_NEAR(c.matrix(1, 1), 0.000061 * 16384.0, 1e-12);
  // Same corrected value as the thesis's reader: (a - off) * scale * esc_ac, a in counts.
  const double a_counts = 17000.0;
  const Eigen::Vector3d a_si = Eigen::Vector3d(0, 0, a_counts) / 16384.0 * g0;
  const double thesis = (a_counts - 2148.34) * 0.000061 * g0;
  EXPECT_NEAR((c.matrix * (a_si - c.offset_mps2)).z(), thesis, 1e-9);
  expect_same_numbers(export_calib_acel(c), "179.260000\n321.780000\n2148.340000\n0.000061\n0.000061\n0.000061\n");
}

TEST(MatlabFiles, CalibGiroUsesTheDatasheetSensitivity) {
  std::istringstream in("66.583000\n66.710000\n44.185000\n");
  const GyroCalibration c = import_calib_giro(in);
  EXPECT_NEAR(c.bias_rads.x(), 66.583 / 131.0 * imu::rad_per_deg, 1e-15);
  expect_same_numbers(export_calib_giro(c), "66.583000\n66.710000\n44.185000\n");
  MatlabScales s;
  s.gyro_fs_code = 3;  // the same counts read at +-2000 dps mean 8x the rate (131/16.4)
  std::istringstream in2("66.583000\n66.710000\n44.185000\n");
  EXPECT_NEAR(import_calib_giro(in2, s).bias_rads.x(), 66.583 / 16.4 * imu::rad_per_deg, 1e-15);
}

TEST(MatlabFiles, CalibMagIsColumnMajorAndAppliedToRowVectors) {
  // h_sc = reshape(v(4:12), 3, 3) = [1 4 7; 2 5 8; 3 6 9]; MATLAB: H_cal = (H - off) * h_sc.
  std::istringstream in("10\n20\n-30\n1\n2\n3\n4\n5\n6\n7\n8\n9\n");
  const MagCalibration c = import_calib_mag(in, {}, 30.0);
  Eigen::Matrix3d h_sc;
  h_sc << 1, 4, 7, 2, 5, 8, 3, 6, 9;
  const Eigen::RowVector3d H(100.0, -50.0, 25.0);  // counts, ASA applied
  const Eigen::RowVector3d off(10.0, 20.0, -30.0);
  const Eigen::RowVector3d matlab = (H - off) * h_sc * 0.15;  // thesis reader, with 0.15 uT/LSB
  Calibration cal;
  cal.mag = c;
  const ImuModel m(cal);
  EXPECT_LT((m.mag_uT(H.transpose() * 0.15) - matlab.transpose()).norm(), 1e-12);
  EXPECT_EQ(c.field_uT.value(), 30.0);
  expect_same_numbers(export_calib_mag(c),
            "10.000000\n20.000000\n-30.000000\n1.000000\n2.000000\n3.000000\n4.000000\n"
            "5.000000\n6.000000\n7.000000\n8.000000\n9.000000\n");
}

TEST(MatlabFiles, MalformedFilesNameTheLine) {
  std::istringstream bad("1\n2\nabc\n");
  try {
    (void)import_calib_giro(bad);
    FAIL() << "no error";
  } catch (const MatlabFileError& e) {
    EXPECT_EQ(e.line(), 3u);
  }
  std::istringstream short_file("1\n2\n");
  EXPECT_THROW((void)import_calib_giro(short_file), MatlabFileError);
  AccelCalibration mis;
  mis.matrix(0, 1) = 0.01;
  EXPECT_THROW((void)export_calib_acel(mis), std::invalid_argument);
}

}  // namespace
}  // namespace bbx::calib
