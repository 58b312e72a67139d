#pragma once
// Maps the records of a parsed dump (libs/parse, docs/dump-format.md) onto the inputs of the
// calibration and self-test functions: the factory record `#[f f]#` (self-tests, six-point,
// min/max, factory averages) and the power-on record `#[l l]#` (averages for the drift check).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <bbx/calib/accel_fit.hpp>
#include <bbx/calib/drift_check.hpp>
#include <bbx/calib/mag_fit.hpp>
#include <bbx/calib/self_test.hpp>
#include <bbx/parse/records.hpp>

namespace bbx::calib {

struct FactoryInputs {
  int accel_fs_code = 0;  ///< CF_ESC_AC (scale of the averages and six-point readings)
  int gyro_fs_code = 0;   ///< CF_ESC_GI
  std::optional<ImuSelfTestInput> imu_self_test;  ///< run at +-2 g / +-250 dps (thesis 2.1.4)
  std::optional<MagSelfTestInput> mag_self_test;  ///< 16-bit, ASA applied by the firmware (B.7)
  /// Six-point readings in m/s^2. The record keeps only the vertical axis of each pose (e.g.
  /// ax with X up), so the other components are zero and the tilt check sees nothing.
  std::optional<SixPointReadings> six_point_mps2;
  /// Min/max per axis in uT: raw counts x ASA factor x 0.15 uT/LSB (the firmware keeps raw
  /// counts, CF_HX_MIN..).
  std::optional<MinMax> mag_min_max_uT;
  std::optional<StaticAverages> averages;       ///< CF_AX..CF_GZ
  std::array<std::uint8_t, 3> asa{128, 128, 128};
  std::vector<std::string> missing;             ///< fields the record lacks (named)
};

/// Never throws on missing fields: each input is nullopt and the field names are in `missing`.
[[nodiscard]] FactoryInputs factory_inputs(const parse::NamedRecord& factory);

/// Power-on averages (OPC_AX..OPC_GZ at OPC_ESC_AC/GI), nullopt if absent (names in missing).
[[nodiscard]] std::optional<StaticAverages> poweron_averages(const parse::NamedRecord& poweron,
                                                             std::vector<std::string>* missing = nullptr);

}  // namespace bbx::calib
