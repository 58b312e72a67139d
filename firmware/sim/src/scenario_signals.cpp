// SPDX-License-Identifier: GPL-3.0-or-later
#include <bbx/rig/scenario_signals.hpp>

#include <cmath>

namespace bbx::rig {
namespace {
// Ask for a value slightly after the event: libs/sim keeps mode timing in whole microseconds and
// may already be up to one lookahead ahead of the board, so a measurement the chip model ends at
// t is still included; the next internal sample is 1 ms away.
constexpr double lookahead_s = 2e-6;
constexpr double tolerance_s = 3e-6;

bbx::sim::MpuConfig to_sim(const MpuConfig& c) {
  bbx::sim::MpuConfig s;
  s.smplrt_div = c.raw[0];
  s.config = c.raw[1];
  s.gyro_config = c.raw[2];
  s.accel_config = c.raw[3];
  s.accel_config2 = c.raw[4];
  return s;
}
}  // namespace

void ScenarioSignals::advance(double t_s) {
  if (t_s > sim_.time_s()) sim_.advance_to(t_s);
}

void ScenarioSignals::mpu_config_written(double t_s, const MpuConfig& cfg) {
  advance(t_s);
  sim_.set_mpu_config(to_sim(cfg));
}

void ScenarioSignals::mag_config_written(double t_s, const MagConfig& cfg) {
  advance(t_s);
  sim_.set_mag_config(bbx::sim::MagConfig{cfg.cntl1, cfg.astc});
}

MpuReading ScenarioSignals::mpu_sample(double t_s, const MpuConfig& cfg) {
  advance(t_s + lookahead_s);
  const bbx::sim::MpuOutput m = sim_.mpu_sample(to_sim(cfg));
  // libs/sim runs the 8 / 32 kHz modes on its 1 kHz clock (docs/scenarios.md): no tick match there.
  if (cfg.sample_rate_hz <= 1000.0 && std::fabs(m.t_s - t_s) > tolerance_s) ++mismatches_;
  const MpuReading r{m.accel_raw, m.temp_raw, m.gyro_raw};
  if (keep_log_) mpu_log_.push_back({t_s, r, cfg.accel_fs_code, cfg.gyro_fs_code});
  return r;
}

MagReading ScenarioSignals::mag_sample(double t_s, const MagConfig& cfg) {
  advance(t_s + lookahead_s);
  // One-shot modes (single, self-test) are back in power-down when their measurement ends;
  // passing that keeps the simulation from seeing a new MODE write.
  std::uint8_t cntl1 = cfg.cntl1;
  const int mode = cntl1 & 0x0F;
  if (mode == 0x1 || mode == 0x8) cntl1 = static_cast<std::uint8_t>(cntl1 & 0xF0u);
  const bbx::sim::MagOutput h = sim_.mag_sample(bbx::sim::MagConfig{cntl1, cfg.astc});
  if (h.measurement == 0 || std::fabs(h.t_measured_s - t_s) > tolerance_s) ++mismatches_;
  const MagReading r{h.h_raw, h.hofl};
  if (keep_log_) mag_log_.push_back({t_s, r});
  return r;
}

std::array<std::uint8_t, 6> ScenarioSignals::mpu_self_test_codes() const {
  const auto& f = sim_.factory_codes();
  return {f.gyro[0], f.gyro[1], f.gyro[2], f.accel[0], f.accel[1], f.accel[2]};
}

std::array<std::uint8_t, 3> ScenarioSignals::mag_asa() const { return sim_.asa(); }

}  // namespace bbx::rig
