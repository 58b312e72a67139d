#pragma once
// Import/export of the thesis's MATLAB calibration text files (Appendix A): one "%f" number per
// line. Their units are counts at the capture's scale; conversions use parse/scales.hpp only.
//   calib_acel.txt: offset x y z (counts), scale x y z (g per count): a_g = (a - off) * scale
//   calib_giro.txt: offset x y z (counts)
//   calib_mag.txt : offset x y z (ASA-adjusted counts), then the 3x3 matrix h_sc in MATLAB
//                   column-major order; applied as row vectors, H_cal = (H - off) * h_sc,
//                   so soft_iron = h_sc^T.
#include <istream>
#include <optional>
#include <stdexcept>
#include <string>

#include <bbx/calib/calibration.hpp>

namespace bbx::calib {

class MatlabFileError : public std::runtime_error {
 public:
  MatlabFileError(const std::string& file, std::size_t line, const std::string& what)
      : std::runtime_error(file + ":" + std::to_string(line) + ": " + what), line_(line) {}
  [[nodiscard]] std::size_t line() const { return line_; }

 private:
  std::size_t line_;
};

/// Scales of the capture the MATLAB files were made from (the thesis: +-2 g, +-250 dps, 16-bit).
struct MatlabScales {
  int accel_fs_code = 0;
  int gyro_fs_code = 0;
  int mag_output_bits = 16;
};

[[nodiscard]] AccelCalibration import_calib_acel(std::istream& in, const MatlabScales& s = {});
[[nodiscard]] GyroCalibration import_calib_giro(std::istream& in, const MatlabScales& s = {});
/// The field strength is not in the file; pass it if known.
[[nodiscard]] MagCalibration import_calib_mag(std::istream& in, const MatlabScales& s = {},
                                              std::optional<double> field_uT = std::nullopt);

/// Throws std::invalid_argument if the accel matrix is not diagonal (the file has no room for
/// misalignment terms).
[[nodiscard]] std::string export_calib_acel(const AccelCalibration& c, const MatlabScales& s = {});
[[nodiscard]] std::string export_calib_giro(const GyroCalibration& c, const MatlabScales& s = {});
[[nodiscard]] std::string export_calib_mag(const MagCalibration& c, const MatlabScales& s = {});

}  // namespace bbx::calib
