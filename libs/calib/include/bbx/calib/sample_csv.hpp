#pragma once
// CSV input/output of samples for bbx-calib. Input: a header naming the columns, either raw
// counts (ax_raw ay_raw az_raw gx_raw gy_raw gz_raw mx_raw my_raw mz_raw, converted by
// bbx::imu::decode with the full-scale codes given, which also adds the flags they imply) or SI
// (ax_mps2 .. gz_rads, mx_uT .. mz_uT); SI columns win when both are present. Optional: index, t_s, flags. Lines starting with '#'
// are comments. Columns may come in any order; unknown columns are ignored.
#include <array>
#include <cstdint>
#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

#include <bbx/imu/sample.hpp>

namespace bbx::calib {

class CsvError : public std::runtime_error {
 public:
  CsvError(std::size_t line, const std::string& column, const std::string& what)
      : std::runtime_error("line " + std::to_string(line) + (column.empty() ? "" : ", column " + column) +
                           ": " + what),
        line_(line), column_(column) {}
  [[nodiscard]] std::size_t line() const { return line_; }
  [[nodiscard]] const std::string& column() const { return column_; }

 private:
  std::size_t line_;
  std::string column_;
};

struct CsvInputParams {
  int accel_fs_code = 0;   ///< ACCEL_FS_SEL of raw columns (0..3: +-2..16 g)
  int gyro_fs_code = 0;    ///< GYRO_FS_SEL of raw columns (0..3: +-250..2000 dps)
  int mag_output_bits = 16;
  std::array<std::uint8_t, 3> mag_asa{128, 128, 128};  ///< ASA bytes for raw mag columns
};

struct SampleTable {
  std::vector<imu::ImuSample> samples;
  bool has_accel = false;
  bool has_gyro = false;
  bool has_mag = false;
  bool accel_from_raw = false;
  bool gyro_from_raw = false;
  bool mag_from_raw = false;
};

/// Throws CsvError (line, column) on a malformed file, std::invalid_argument on bad params.
[[nodiscard]] SampleTable read_sample_csv(std::istream& in, const CsvInputParams& params = {});

/// Writes t_s, index, the SI columns and flags (the calibrated CSV of `bbx-calib apply`).
[[nodiscard]] std::string write_sample_csv(const std::vector<imu::ImuSample>& samples);

}  // namespace bbx::calib
