#pragma once
// The content of a calibration file (docs/calibration-file.md). Parameters are SI and in each
// sensor's own frame (docs/conventions.md, "Sensor frames"): gyro/accel in `mpu`, mag in `mag`.
//   gyro:  corrected_rads = raw_rads - bias_rads
//   accel: corrected_mps2 = matrix * (raw_mps2 - offset_mps2)
//   mag:   corrected_uT   = soft_iron * (raw_uT - hard_iron_uT)
#include <optional>
#include <string>

#include <Eigen/Core>

#include <bbx/calib/drift_check.hpp>
#include <bbx/calib/fit_report.hpp>
#include <bbx/calib/self_test.hpp>

namespace bbx::calib {

inline constexpr int calibration_schema_version = 1;

struct GyroCalibration {
  bool calibrated = false;  ///< false: identity (bias 0), method "none"
  Eigen::Vector3d bias_rads = Eigen::Vector3d::Zero();
  FitReport report{"none", "bias", {}, {}, {}};
};

struct AccelCalibration {
  bool calibrated = false;
  Eigen::Vector3d offset_mps2 = Eigen::Vector3d::Zero();
  Eigen::Matrix3d matrix = Eigen::Matrix3d::Identity();
  FitReport report{"none", "axis", {}, {}, {}};
};

struct MagCalibration {
  bool calibrated = false;
  Eigen::Vector3d hard_iron_uT = Eigen::Vector3d::Zero();
  Eigen::Matrix3d soft_iron = Eigen::Matrix3d::Identity();
  std::optional<double> field_uT;  ///< null when unknown (e.g. imported calib_mag.txt)
  FitReport report{"none", "eye", {}, {}, {}};
};

struct Provenance {
  std::string tool = "bbx-calib";
  std::string tool_version;
  std::string git_hash;
  std::string created_utc;   ///< ISO 8601, e.g. 2026-12-14T19:00:00Z
  std::string command;       ///< subcommand and method that produced the file
  std::string input_path;
  std::string input_sha256;  ///< of the input file's bytes
  bool forced = false;       ///< written despite failed gates (--force)
};

struct Calibration {
  int schema_version = calibration_schema_version;
  Provenance provenance;
  GyroCalibration gyro;
  AccelCalibration accel;
  MagCalibration mag;
  std::optional<ImuSelfTestResult> imu_self_test;
  std::optional<MagSelfTestResult> mag_self_test;
  std::optional<DriftResult> drift;
};

}  // namespace bbx::calib
