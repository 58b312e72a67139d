#include <bbx/calib/matlab_files.hpp>

#include <cmath>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>

namespace bbx::calib {

namespace {

std::vector<double> read_numbers(std::istream& in, const std::string& file, std::size_t count) {
  std::vector<double> v;
  std::string line;
  std::size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream ls(line);
    std::string tok;
    while (ls >> tok) {
      std::size_t used = 0;
      double x = 0.0;
      try {
        x = std::stod(tok, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != tok.size() || !std::isfinite(x)) {
        throw MatlabFileError(file, line_no, "not a number: '" + tok + "'");
      }
      v.push_back(x);
    }
  }
  if (v.size() != count) {
    throw MatlabFileError(file, line_no,
                          fmt::format("expected {} numbers, found {}", count, v.size()));
  }
  return v;
}

double accel_lsb(const MatlabScales& s) {
  const auto l = imu::accel_lsb_per_g(s.accel_fs_code);
  if (!l) throw std::invalid_argument("bad accel full-scale code");
  return *l;
}
double gyro_lsb(const MatlabScales& s) {
  const auto l = imu::gyro_lsb_per_dps(s.gyro_fs_code);
  if (!l) throw std::invalid_argument("bad gyro full-scale code");
  return *l;
}
double mag_lsb_uT(const MatlabScales& s) {
  const auto l = imu::mag_uT_per_lsb(s.mag_output_bits);
  if (!l) throw std::invalid_argument("mag output bits must be 16 or 14");
  return *l;
}

}  // namespace

AccelCalibration import_calib_acel(std::istream& in, const MatlabScales& s) {
  const auto v = read_numbers(in, "calib_acel.txt", 6);
  const double lsb = accel_lsb(s);
  AccelCalibration c;
  c.calibrated = true;
  // a_mps2_cal = (a_raw - off) * scale * g0 with a_raw = a_mps2 * lsb / g0
  //            = (scale * lsb) * (a_mps2 - off * g0 / lsb)
  c.offset_mps2 << v[0], v[1], v[2];
  c.offset_mps2 *= imu::standard_gravity_mps2 / lsb;
  c.matrix = Eigen::Vector3d(v[3] * lsb, v[4] * lsb, v[5] * lsb).asDiagonal();
  c.report.method = "import_matlab";
  c.report.model = "axis";
  c.report.notes.emplace_back(fmt::format("imported from calib_acel.txt at +-{:g} g",
                                          *imu::accel_full_scale_g(s.accel_fs_code)));
  return c;
}

GyroCalibration import_calib_giro(std::istream& in, const MatlabScales& s) {
  const auto v = read_numbers(in, "calib_giro.txt", 3);
  const double lsb = gyro_lsb(s);
  GyroCalibration c;
  c.calibrated = true;
  c.bias_rads << v[0], v[1], v[2];
  c.bias_rads *= imu::rad_per_deg / lsb;
  c.report.method = "import_matlab";
  c.report.model = "bias";
  c.report.notes.emplace_back(
      "imported from calib_giro.txt; converted with the datasheet sensitivity (the thesis's "
      "reader uses 250/32767 dps per count instead of 1/131)");
  return c;
}

MagCalibration import_calib_mag(std::istream& in, const MatlabScales& s,
                                std::optional<double> field_uT) {
  const auto v = read_numbers(in, "calib_mag.txt", 12);
  const double k = mag_lsb_uT(s);
  MagCalibration c;
  c.calibrated = true;
  c.hard_iron_uT = Eigen::Vector3d(v[0], v[1], v[2]) * k;
  Eigen::Matrix3d h_sc;  // reshape(calibMag(4:12), 3, 3): column-major
  for (int col = 0; col < 3; ++col) {
    for (int row = 0; row < 3; ++row) h_sc(row, col) = v[static_cast<std::size_t>(3 + 3 * col + row)];
  }
  c.soft_iron = h_sc.transpose();
  c.field_uT = field_uT;
  c.report.method = "import_matlab";
  c.report.model = (h_sc - Eigen::Matrix3d(h_sc.diagonal().asDiagonal())).isZero(0.0) ? "diag" : "sym";
  c.report.notes.emplace_back(
      "imported from calib_mag.txt; counts converted with the datasheet 0.15 uT/LSB (the thesis "
      "uses 4912/32760); a file written by calibracao_lq carries the unfixed 1/r^2 scale");
  return c;
}

std::string export_calib_acel(const AccelCalibration& c, const MatlabScales& s) {
  Eigen::Matrix3d off = c.matrix;
  off.diagonal().setZero();
  if (!off.isZero(0.0)) {
    throw std::invalid_argument("calib_acel.txt cannot hold misalignment terms (matrix not diagonal)");
  }
  const double lsb = accel_lsb(s);
  const Eigen::Vector3d off_raw = c.offset_mps2 * lsb / imu::standard_gravity_mps2;
  std::string out;
  for (int i = 0; i < 3; ++i) out += fmt::format("{:f}\n", off_raw[i]);
  for (int i = 0; i < 3; ++i) out += fmt::format("{:f}\n", c.matrix(i, i) / lsb);
  return out;
}

std::string export_calib_giro(const GyroCalibration& c, const MatlabScales& s) {
  const double lsb = gyro_lsb(s);
  std::string out;
  for (int i = 0; i < 3; ++i) out += fmt::format("{:f}\n", c.bias_rads[i] / imu::rad_per_deg * lsb);
  return out;
}

std::string export_calib_mag(const MagCalibration& c, const MatlabScales& s) {
  const double k = mag_lsb_uT(s);
  std::string out;
  for (int i = 0; i < 3; ++i) out += fmt::format("{:f}\n", c.hard_iron_uT[i] / k);
  const Eigen::Matrix3d h_sc = c.soft_iron.transpose();
  for (int col = 0; col < 3; ++col) {
    for (int row = 0; row < 3; ++row) out += fmt::format("{:f}\n", h_sc(row, col));
  }
  return out;
}

}  // namespace bbx::calib
