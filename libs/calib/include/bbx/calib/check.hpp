#pragma once
// `bbx-calib check`: evaluates a calibration on new data (docs/calibration-file.md, "check").
// Each sensor present in the input is corrected with the calibration and compared against what
// it must measure; a gate per sensor decides whether the calibration still holds.
#include <bbx/calib/calibration.hpp>
#include <bbx/calib/command.hpp>
#include <bbx/calib/sample_input.hpp>
#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>

namespace bbx::calib {

struct CheckParams {
  /// |a| the corrected accelerometer must read in static intervals [m/s^2].
  double gravity_mps2 = imu::standard_gravity_mps2;
  /// Largest rms of |a_corrected| - g over the static intervals [mg], > 0. 20 mg is ~1.1 deg of
  /// tilt error, the level at which the accelerometer fit gates also refuse a calibration.
  double accel_residual_max_mg = 20.0;
  /// Largest |corrected gyro rate| in any static interval, any axis [deg/s], > 0. 0.5 dps
  /// integrates to 30 deg of heading per minute: the bias has moved, recalibrate.
  double gyro_static_rate_max_dps = 0.5;
  /// Largest rms radial residual of the corrected magnetometer [% of the field], > 0.
  double mag_residual_max_percent = 5.0;
  [[nodiscard]] std::vector<std::string> validate() const;
};

/// verdict check_failed if a gate failed; `json` and `text` carry every figure and gate.
[[nodiscard]] CommandResult check_command(const SampleInput& in, const Calibration& c,
                                          const std::string& calib_name, const CheckParams& p = {});

}  // namespace bbx::calib
