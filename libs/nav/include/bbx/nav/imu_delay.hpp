#pragma once
// Group delay of the MPU-9250's digital low-pass filters (MPU-9250 Register Map rev 1.4: register
// 26 CONFIG DLPF_CFG for the gyro, register 29 ACCEL_CONFIG_2 A_DLPF_CFG for the accelerometer,
// FCHOICE_B = 0): a sample stamped t holds the filtered motion at about t - delay. The AK8963
// has no such filter and GPS epochs are stamped at the fix, so navigation reads the gyro and
// accelerometer at t + delay to put all sensors on one clock (docs/nav.md "Sensor time").
#include <optional>
#include <string>

#include <bbx/parse/dump.hpp>

namespace bbx::nav {

struct ImuFilterDelay {
  double gyro_s = 0.0;   ///< 0..0.05
  double accel_s = 0.0;  ///< 0..0.05
  std::string source;    ///< where the delays came from (register codes), for the sidecar
};

/// Datasheet delay of a DLPF code 0..7; nullopt for any other code.
[[nodiscard]] std::optional<double> gyro_dlpf_delay_s(int dlpf_cfg);
[[nodiscard]] std::optional<double> accel_dlpf_delay_s(int a_dlpf_cfg);
/// Both delays from the codes; nullopt if either code is unknown.
[[nodiscard]] std::optional<ImuFilterDelay> imu_filter_delay(int dlpf_cfg, int a_dlpf_cfg);
/// From a dump's m header (gyro_dlpf_cfg, accel_dlpf_cfg; docs/dump-format.md); nullopt when the
/// header does not carry both (format 1): the delays are then not compensated.
[[nodiscard]] std::optional<ImuFilterDelay> imu_filter_delay(const parse::ParseResult& dump);

}  // namespace bbx::nav
