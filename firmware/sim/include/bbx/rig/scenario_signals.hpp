// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// SensorSignals answered by libs/sim's online DeviceModel (docs/scenarios.md (a)): the virtual
// chips keep the register protocol and timing, the simulation supplies the physics.
#include <bbx/rig/signals.hpp>
#include <bbx/sim/device_model.hpp>

#include <cstdint>
#include <vector>

namespace bbx::rig {

/// What the chips latched, with the scenario time: the rig's truth for checking a dump record by
/// record (the values the firmware should have stored).
struct LatchedMpu {
  double t_s = 0.0;
  MpuReading reading;
  int accel_fs_code = 0;
  int gyro_fs_code = 0;
};
struct LatchedMag {
  double t_s = 0.0;
  MagReading reading;
};

class ScenarioSignals final : public SensorSignals {
 public:
  explicit ScenarioSignals(bbx::sim::DeviceModel& sim, bool keep_log = false)
      : sim_(sim), keep_log_(keep_log) {}

  void mpu_config_written(double t_s, const MpuConfig& cfg) override;
  void mag_config_written(double t_s, const MagConfig& cfg) override;
  MpuReading mpu_sample(double t_s, const MpuConfig& cfg) override;
  MagReading mag_sample(double t_s, const MagConfig& cfg) override;
  [[nodiscard]] std::array<std::uint8_t, 6> mpu_self_test_codes() const override;
  [[nodiscard]] std::array<std::uint8_t, 3> mag_asa() const override;

  /// Samples whose simulated tick/measurement time disagreed with the chip model's by > 3 us.
  [[nodiscard]] std::uint64_t timing_mismatches() const { return mismatches_; }
  [[nodiscard]] const std::vector<LatchedMpu>& mpu_log() const { return mpu_log_; }
  [[nodiscard]] const std::vector<LatchedMag>& mag_log() const { return mag_log_; }

 private:
  void advance(double t_s);
  bbx::sim::DeviceModel& sim_;
  bool keep_log_;
  std::vector<LatchedMpu> mpu_log_;
  std::vector<LatchedMag> mag_log_;
  std::uint64_t mismatches_ = 0;
};

}  // namespace bbx::rig
