#pragma once
// Reads an imu.csv as written by bbx-parse (docs/dump-format.md) or any CSV with the same SI
// column names: t_s, ax_mps2..az_mps2, gx_rads..gz_rads and, for MARG, mx_uT..mz_uT; `index`
// is optional (row number otherwise); other columns are ignored. Per-sensor frames as in
// docs/conventions.md. Errors carry the line and column.
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <bbx/imu/sample.hpp>

namespace bbx::fuse_app {

struct CsvInputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

[[nodiscard]] std::vector<imu::ImuSample> read_imu_csv(std::string_view text, bool need_mag);

}  // namespace bbx::fuse_app
