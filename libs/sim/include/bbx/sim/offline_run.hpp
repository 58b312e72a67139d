#pragma once
// Offline simulation: run a whole scenario with its fixed SensorConfig and collect truth, samples
// and the true error set. For calibration/fusion tests and bbx-sim.
//
//   auto result = bbx::sim::simulate(scenario, 42);
//   result.samples[i].accel_mps2   // datasheet SI (bbx::parse scales), MPU frame
//   result.truth[i]                // truth at the same tick
#include <cstdint>
#include <vector>

#include <bbx/imu/sample.hpp>
#include <bbx/sim/ak8963_registers.hpp>
#include <bbx/sim/device_errors.hpp>
#include <bbx/sim/mpu_registers.hpp>
#include <bbx/sim/nmea.hpp>
#include <bbx/sim/scenario.hpp>
#include <bbx/sim/truth.hpp>

namespace bbx::sim {

/// What the firmware would read at one data-ready tick (it reads the AK8963 at every tick).
struct TickRegisters {
  MpuOutput mpu;
  MagOutput mag;
};

struct SimResult {
  /// Truth at every data-ready tick (100 Hz for the default SMPLRT_DIV 9), same t_s as samples.
  std::vector<TruthState> truth;
  /// Decoded samples: raw counts + datasheet SI (mag with ASA applied), t_s = tick time,
  /// index = tick number; flags: saturation, mag overflow (HOFL), mag not fresh (no DRDY).
  std::vector<bbx::imu::ImuSample> samples;
  /// Register values per tick (incl. TEMP_OUT, ST1, ST2).
  std::vector<TickRegisters> registers;
  /// The error set used (exactly the scenario's), ASA included.
  DeviceErrors errors;
  MpuConfig mpu_config;
  MagConfig mag_config;
  std::vector<CrashTruth> crashes;
  std::vector<NmeaSentence> nmea;
  std::vector<ScenarioEvent> events;
  /// True gyro bias / accel offset at each tick (constant + random walk + temperature).
  std::vector<Eigen::Vector3d> gyro_bias_rads;
  std::vector<Eigen::Vector3d> accel_offset_mps2;
};

[[nodiscard]] SimResult simulate(const Scenario& scenario, std::uint64_t seed);

/// Truth sampled at internal_rate_hz (1 kHz) over the whole scenario (for tests that need it).
[[nodiscard]] std::vector<TruthState> truth_at_rate(const Scenario& scenario, double rate_hz);

}  // namespace bbx::sim
