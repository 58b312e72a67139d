#pragma once
// Online simulation for the firmware rig: the sensor models run on the chip's 1 kHz internal
// clock from t = 0, independently of the configuration the firmware reads with; the firmware's
// register writes change what is quantised and output from the time they are made.
//
//   bbx::sim::DeviceModel sim(scenario, seed);
//   sim.advance_to(t_s);                       // never backwards
//   bbx::sim::MpuOutput m = sim.mpu_sample(cfg);  // registers at the last tick <= t_s
//   bbx::sim::MagOutput h = sim.mag_sample(mag_cfg);
//   sim.mag_data_read();                       // firmware read ST2
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include <bbx/sim/ak8963_registers.hpp>
#include <bbx/sim/mpu_registers.hpp>
#include <bbx/sim/nmea.hpp>
#include <bbx/sim/scenario.hpp>
#include <bbx/sim/truth.hpp>

namespace bbx::sim {

class Trajectory;

class DeviceModel {
 public:
  /// seed drives every noise/random-walk stream (and GPS noise); the motion is the scenario's.
  DeviceModel(const Scenario& scenario, std::uint64_t seed);
  ~DeviceModel();
  DeviceModel(DeviceModel&&) noexcept;
  DeviceModel& operator=(DeviceModel&&) noexcept;
  DeviceModel(const DeviceModel&) = delete;
  DeviceModel& operator=(const DeviceModel&) = delete;

  /// Runs the internal 1 kHz models up to and including the last internal sample <= t_s (the
  /// first call, e.g. advance_to(0), runs sample 0; before it mpu_sample() returns zeros).
  /// Throws std::invalid_argument if t_s < time_s() or t_s < 0.
  void advance_to(double t_s);
  [[nodiscard]] double time_s() const;
  [[nodiscard]] double duration_s() const;

  /// The model starts with the chip's power-on register values (all five bytes 0: DLPF 0, +-2 g,
  /// +-250 dps, SMPLRT_DIV 0) and the AK8963 in power-down, like the real device.
  /// MPU configuration registers as the firmware has written them, effective from now (self-test
  /// bits enter the signal path before the DLPF; FS changes the ADC range and quantisation).
  void set_mpu_config(const MpuConfig& config);
  /// set_mpu_config(config), then the output registers of the last data-ready tick <= time_s().
  /// Ticks are the internal samples k with k % (1 + SMPLRT_DIV) == 0.
  [[nodiscard]] MpuOutput mpu_sample(const MpuConfig& config);
  /// Time of the first data-ready tick strictly after time_s() for this configuration.
  [[nodiscard]] double next_mpu_tick_s(const MpuConfig& config) const;

  /// A firmware write of CNTL1/ASTC: (re)starts the chip's measurement timing now (continuous
  /// modes restart their period; single/self-test mode take one new measurement 7.2 ms later).
  void set_mag_config(const MagConfig& config);
  /// As set_mag_config, but as if CNTL1 had been written one period before now: in a continuous
  /// mode a measurement is ready immediately (offline runs use it at t = 0).
  void preset_mag_config(const MagConfig& config);
  /// If config differs from the last one passed here or to set_mag_config, set_mag_config(config)
  /// first; then the data/status registers at time_s().
  [[nodiscard]] MagOutput mag_sample(const MagConfig& config);
  /// The firmware read ST2 (end of a data read): clears DRDY and DOR (datasheet 8.3.3, 8.3.5).
  void mag_data_read();

  /// Factory OTP self-test codes and the AK8963 fuse ROM (ASA) as the registers hold them.
  [[nodiscard]] const MpuFactoryCodes& factory_codes() const;
  [[nodiscard]] std::array<std::uint8_t, 3> asa() const;

  /// Truth at time_s() (or any time) and the scenario's artefacts.
  [[nodiscard]] TruthState truth() const;
  [[nodiscard]] const Trajectory& trajectory() const;
  [[nodiscard]] const std::vector<NmeaSentence>& nmea() const;  ///< UART3 bytes and times
  [[nodiscard]] const std::vector<ScenarioEvent>& events() const;  ///< serial/button inputs
  [[nodiscard]] const DeviceErrors& errors() const;
  /// The true gyro bias / accel offset right now (constant part + random walk + temperature).
  [[nodiscard]] Eigen::Vector3d gyro_bias_now_rads() const;
  [[nodiscard]] Eigen::Vector3d accel_offset_now_mps2() const;
  [[nodiscard]] double temperature_degC() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bbx::sim
