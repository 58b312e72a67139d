// Acceptance 2: with --alignment none --init identity --beta 0.1 on 100 Hz SI input, bbx-fuse
// --marg and --imu agree with the x-io MATLAB class MadgwickAHRS (run in GNU Octave 7.3; the
// reference numbers and how they were produced are in testdata/ref/README.md) to 1e-9 in every
// quaternion component. Checked through the library and through the command-line tool.
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include <bbx/fusion/fuse.hpp>

#include "numeric_csv.hpp"

namespace {

using bbx::fusion::test::NumericCsv;
using bbx::fusion::test::read_numeric_csv;

const std::string ref_dir = BBX_TESTDATA_DIR "/ref";

std::vector<bbx::imu::ImuSample> load_input() {
  const NumericCsv in = read_numeric_csv(ref_dir + "/madgwick_input.csv");
  std::vector<bbx::imu::ImuSample> samples;
  for (const auto& r : in.rows) {
    bbx::imu::ImuSample s;
    s.index = static_cast<std::uint32_t>(r[in.col("index")]);
    s.t_s = r[in.col("t_s")];
    s.accel_mps2 = {r[in.col("ax_mps2")], r[in.col("ay_mps2")], r[in.col("az_mps2")]};
    s.gyro_rads = {r[in.col("gx_rads")], r[in.col("gy_rads")], r[in.col("gz_rads")]};
    s.mag_uT = {r[in.col("mx_uT")], r[in.col("my_uT")], r[in.col("mz_uT")]};
    samples.push_back(s);
  }
  return samples;
}

void expect_matches_reference(const NumericCsv& out, const NumericCsv& ref, double euler_tol_deg,
                              const std::string& what) {
  ASSERT_EQ(out.rows.size(), ref.rows.size()) << what;
  ASSERT_EQ(ref.rows.size(), 1000u) << what;
  double max_q = 0.0, max_e = 0.0;
  for (std::size_t k = 0; k < ref.rows.size(); ++k) {
    ASSERT_EQ(out.rows[k][out.col("index")], ref.rows[k][ref.col("index")]) << what << " row " << k;
    for (const char* c : {"qw", "qx", "qy", "qz"}) {
      const double d = std::abs(out.rows[k][out.col(c)] - ref.rows[k][ref.col(c)]);
      max_q = std::max(max_q, d);
      ASSERT_LE(d, 1e-9) << what << " row " << k << " " << c;
    }
    for (const char* c : {"roll_deg", "pitch_deg", "yaw_deg"}) {
      const double d = std::abs(out.rows[k][out.col(c)] - ref.rows[k][ref.col(c)]);
      max_e = std::max(max_e, d);
      ASSERT_LE(d, euler_tol_deg) << what << " row " << k << " " << c;
    }
  }
  ::testing::Test::RecordProperty(what + "_max_abs_q_diff", std::to_string(max_q));
  std::cout << what << ": max |dq| = " << max_q << ", max |d euler| = " << max_e << " deg\n";
}

NumericCsv library_output(bbx::fusion::FusionMode mode) {
  bbx::fusion::FuseParams p;
  p.mode = mode;
  p.alignment = bbx::fusion::Alignment::none();
  p.init = bbx::fusion::InitMode::identity;
  p.madgwick.beta = 0.1;
  const auto r = bbx::fusion::fuse(load_input(), p);
  EXPECT_EQ(r.sample_period_s, 0.01);  // from the time base, snapped to exactly 1/100 Hz
  EXPECT_EQ(r.skipped_zero_accel, 1u);  // row 500
  EXPECT_EQ(r.skipped_zero_mag, mode == bbx::fusion::FusionMode::marg ? 1u : 0u);  // row 700
  NumericCsv t;
  t.names = {"index", "qw", "qx", "qy", "qz", "roll_deg", "pitch_deg", "yaw_deg"};
  for (const auto& s : r.samples)
    t.rows.push_back({static_cast<double>(s.index), s.nwu_from_f.w(), s.nwu_from_f.x(),
                      s.nwu_from_f.y(), s.nwu_from_f.z(), s.euler.roll_deg, s.euler.pitch_deg,
                      s.euler.yaw_deg});
  return t;
}

TEST(OctaveReference, LibraryImu) {
  expect_matches_reference(library_output(bbx::fusion::FusionMode::imu),
                           read_numeric_csv(ref_dir + "/madgwick_ref_imu.csv"), 1e-9, "lib_imu");
}
TEST(OctaveReference, LibraryMarg) {
  expect_matches_reference(library_output(bbx::fusion::FusionMode::marg),
                           read_numeric_csv(ref_dir + "/madgwick_ref_marg.csv"), 1e-9, "lib_marg");
}

// The command-line tool, as the acceptance item states it. Euler angles are printed with 9
// decimals, hence the 1e-8 deg tolerance on them.
TEST(OctaveReference, CommandLine) {
  const auto dir = std::filesystem::temp_directory_path() / "bbx_fusion_octave_ref_test";
  std::filesystem::create_directories(dir);
  for (const std::string mode : {"imu", "marg"}) {
    const auto out = (dir / ("out_" + mode + ".csv")).string();
    const std::string cmd = std::string("\"") + BBX_FUSE_EXE + "\" \"" + ref_dir +
                            "/madgwick_input.csv\" --" + mode +
                            " --alignment none --init identity --beta 0.1 -o \"" + out +
                            "\" 2> \"" + (dir / "stderr.txt").string() + "\"";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    expect_matches_reference(read_numeric_csv(out),
                             read_numeric_csv(ref_dir + "/madgwick_ref_" + mode + ".csv"), 1e-8,
                             "cli_" + mode);
  }
}

}  // namespace
