// bbx-calib end to end: exit codes, written files, refusals naming the gate (runs the binary).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include <bbx/calib/sample_csv.hpp>

#include "constructed.hpp"

namespace bbx::calib {
namespace {

namespace fs = std::filesystem;

struct CmdResult {
  int code = -1;
  std::string out;
  std::string err;
};

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("bbx_calib_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  CmdResult run(const std::string& args) const {
    const std::string cmd = std::string(BBX_CALIB_EXE) + " " + args + " > " + (dir_ / "out").string() +
                            " 2> " + (dir_ / "err").string();
    const int st = std::system(cmd.c_str());
    CmdResult r;
    r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    r.out = slurp(dir_ / "out");
    r.err = slurp(dir_ / "err");
    return r;
  }
  static std::string slurp(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
  }
  std::string write_mag_csv(const std::string& name, const std::vector<Eigen::Vector3d>& h) const {
    std::string s = "t_s,mx_uT,my_uT,mz_uT\n";
    for (std::size_t i = 0; i < h.size(); ++i) {
      s += std::to_string(0.01 * static_cast<double>(i)) + "," + std::to_string(h[i].x()) + "," +
           std::to_string(h[i].y()) + "," + std::to_string(h[i].z()) + "\n";
    }
    const fs::path p = dir_ / name;
    std::ofstream(p) << s;
    return p.string();
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  static std::string testdata(const std::string& name) { return std::string(BBX_TESTDATA_DIR) + "/" + name; }
  fs::path dir_;
};

Eigen::Matrix3d W() {
  Eigen::Matrix3d w;
  w << 0.96, 0.02, -0.015, 0.02, 1.09, 0.01, -0.015, 0.01, 0.95;
  return w;
}

TEST_F(Cli, MagSymWritesTheContractKeysDeterministically) {
  const auto h = test::distorted_sphere(test::fibonacci_sphere(3000), 30.0, W(),
                                        Eigen::Vector3d(14.6, 17.1, -38.4), 0.3, 5);
  const std::string csv = write_mag_csv("mag.csv", h);
  const std::string args = "mag " + csv + " --method sym --date 2026-12-14T00:00:00Z -o ";
  const CmdResult r = run(args + path("a.json"));
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const auto j = nlohmann::json::parse(slurp(path("a.json")));
  EXPECT_EQ(j.at("mag").at("model"), "sym");
  EXPECT_NEAR(j.at("mag").at("hard_iron_uT").at(0).get<double>(), 14.6, 0.1);
  EXPECT_EQ(j.at("mag").at("soft_iron").size(), 3u);
  EXPECT_EQ(j.at("provenance").at("input_sha256").get<std::string>().size(), 64u);
  EXPECT_EQ(j.at("accel").at("calibrated"), false);
  ASSERT_EQ(run(args + path("b.json")).code, 0);
  EXPECT_EQ(slurp(path("a.json")), slurp(path("b.json")));
}

TEST_F(Cli, PlanarMagDataAreRefusedWithTheGateNamed) {
  std::vector<Eigen::Vector3d> h;
  for (int i = 0; i < 2000; ++i) {
    const double a = 0.01 * i;
    h.emplace_back(20.0 * std::cos(a) + 5.0, 22.0 * std::sin(a) - 3.0, -8.0);
  }
  const std::string csv = write_mag_csv("car.csv", h);
  const CmdResult r = run("mag " + csv + " --method sym -o " + path("c.json"));
  EXPECT_EQ(r.code, 5);  // refused by a quality gate (docs/exit-codes.md)
  EXPECT_NE(r.out.find("mag.planarity"), std::string::npos);
  EXPECT_NE(r.out.find("--method 2d"), std::string::npos);
  EXPECT_FALSE(fs::exists(path("c.json")));
  const CmdResult r2 = run("mag " + csv + " --method 2d -o " + path("c.json"));
  EXPECT_EQ(r2.code, 0) << r2.out;
  EXPECT_TRUE(fs::exists(path("c.json")));
  const CmdResult r3 = run("mag " + csv + " --method sym --force -o " + path("d.json"));
  EXPECT_EQ(r3.code, 0);
  EXPECT_EQ(nlohmann::json::parse(slurp(path("d.json"))).at("provenance").at("forced"), true);
}

TEST_F(Cli, SelftestOnTheThesisExampleFailsPerDatasheet) {
  const CmdResult r = run("selftest " + testdata("dump-full.txt") + " --json");
  EXPECT_EQ(r.code, 7) << r.err;  // check failed: a self-test failed
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("mag").at("passed"), false);
  EXPECT_EQ(j.at("mag").at("thesis_code_passed"), true);
  EXPECT_DOUBLE_EQ(j.at("mag").at("verdicts").at(2).at("measured").get<double>(), -737.0);
}

TEST_F(Cli, FactoryWritesSixPointMinMaxAndSelfTests) {
  const CmdResult r = run("factory " + testdata("dump-full.txt") + " --date 2026-12-14T00:00:00Z -o " + path("f.json"));
  EXPECT_EQ(r.code, 7) << r.out << r.err;  // written, but a self-test failed
  const auto j = nlohmann::json::parse(slurp(path("f.json")));
  // six_x_up 16563, six_x_down -16205 at +-2 g: offset (16563 - 16205)/2 = 179 counts.
  EXPECT_NEAR(j.at("accel").at("offset_mps2").at(0).get<double>(), 179.0 / 16384.0 * 9.80665, 1e-12);
  EXPECT_EQ(j.at("accel").at("method"), "six_point");
  EXPECT_EQ(j.at("mag").at("method"), "minmax");
  EXPECT_EQ(j.at("self_test").at("mag").at("passed"), false);
  EXPECT_TRUE(j.contains("drift"));
}

TEST_F(Cli, ApplyWritesCorrectedSi) {
  const auto h = test::distorted_sphere(test::fibonacci_sphere(500), 30.0, W(), Eigen::Vector3d(1, 2, 3));
  const std::string csv = write_mag_csv("m.csv", h);
  ASSERT_EQ(run("mag " + csv + " --method sym -o " + path("cal.json")).code, 0);
  ASSERT_EQ(run("apply " + csv + " -c " + path("cal.json") + " -o " + path("out.csv")).code, 0);
  std::ifstream f(path("out.csv"));
  const SampleTable t = read_sample_csv(f);
  ASSERT_EQ(t.samples.size(), 500u);
  const auto j = nlohmann::json::parse(slurp(path("cal.json")));
  const double field = j.at("mag").at("field_uT").get<double>();
  for (const auto& s : t.samples) EXPECT_NEAR(s.mag_uT.norm(), field, 0.01);
  const CmdResult c = run("check " + csv + " -c " + path("cal.json"));
  EXPECT_EQ(c.code, 0) << c.out;
}

TEST_F(Cli, ImportExportRoundTrip) {
  std::ofstream(path("calib_acel.txt")) << "179.260000\n321.780000\n2148.340000\n0.000061\n0.000061\n0.000061\n";
  std::ofstream(path("calib_giro.txt")) << "66.583000\n66.710000\n44.185000\n";
  ASSERT_EQ(run("import --acel " + path("calib_acel.txt") + " --giro " + path("calib_giro.txt") +
                " -o " + path("i.json")).code, 0);
  fs::create_directories(dir_ / "x");
  ASSERT_EQ(run("export -c " + path("i.json") + " --dir " + (dir_ / "x").string()).code, 0);
  // export -> import is exact to 1e-9 relative: every number of the exported files equals the
  // original's, and a second import reproduces every parameter.
  for (const char* name : {"calib_acel.txt", "calib_giro.txt"}) {
    std::istringstream a(slurp(path(name))), b(slurp(dir_ / "x" / name));
    double x = 0.0, y = 0.0;
    int n = 0;
    while (a >> x) {
      ASSERT_TRUE(b >> y) << name;
      EXPECT_NEAR(y, x, 1e-9 * std::abs(x)) << name << " number " << n++;
    }
  }
  ASSERT_EQ(run("import --acel " + (dir_ / "x" / "calib_acel.txt").string() + " --giro " +
                (dir_ / "x" / "calib_giro.txt").string() + " -o " + path("j.json")).code, 0);
  const auto i = nlohmann::json::parse(slurp(path("i.json")));
  const auto j = nlohmann::json::parse(slurp(path("j.json")));
  for (std::size_t k = 0; k < 3; ++k) {
    const double bi = i.at("gyro").at("bias_rads").at(k).get<double>();
    EXPECT_NEAR(j.at("gyro").at("bias_rads").at(k).get<double>(), bi, 1e-9 * std::abs(bi));
    const double oi = i.at("accel").at("offset_mps2").at(k).get<double>();
    EXPECT_NEAR(j.at("accel").at("offset_mps2").at(k).get<double>(), oi, 1e-9 * std::abs(oi));
    const double mi = i.at("accel").at("matrix").at(k).at(k).get<double>();
    EXPECT_NEAR(j.at("accel").at("matrix").at(k).at(k).get<double>(), mi, 1e-9 * std::abs(mi));
  }
  EXPECT_EQ(run("mag /nonexistent.csv").code, 3);  // unreadable input
}

TEST_F(Cli, DefaultMethodsAndGyroOnADump) {
  // Default --method of each subcommand (gyro: mean); dump-small.txt has only 4 samples.
  const CmdResult r = run("gyro " + testdata("dump-small.txt"));
  EXPECT_EQ(r.code, 5) << r.out << r.err;
  EXPECT_NE(r.out.find("gyro.samples"), std::string::npos);
  EXPECT_NE(r.out.find("method mean"), std::string::npos);
}

}  // namespace
}  // namespace bbx::calib
