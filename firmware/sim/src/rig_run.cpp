// SPDX-License-Identifier: GPL-3.0-or-later
#include <bbx/rig/keypad.hpp>
#include <bbx/rig/rig_run.hpp>
#include <bbx/rig/scenario_signals.hpp>
#include <bbx/sim/scenario_json.hpp>
#include <bbx/sim/device_model.hpp>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <random>
#include <stdexcept>

namespace bbx::rig {
namespace {

constexpr double console_baud = 115200.0;  // HARDWARE.md: UART0 115200 8N1

Button to_button(bbx::sim::Button b) {
  switch (b) {
    case bbx::sim::Button::select: return Button::select;
    case bbx::sim::Button::up: return Button::up;
    case bbx::sim::Button::down: return Button::down;
    case bbx::sim::Button::left: return Button::left;
    case bbx::sim::Button::right: return Button::right;
  }
  return Button::none;
}

}  // namespace

RigRun run_rig(const RigParams& p) {
  const bbx::sim::Scenario scenario = bbx::sim::load_scenario_file(p.scenario_path);
  const auto problems = scenario.validate();
  if (!problems.empty())
    throw std::runtime_error("bbx-rig: " + p.scenario_path + ": " + problems.front());
  RigRun out;
  out.seed = p.seed.value_or(scenario.seed);
  out.scenario_duration_s = scenario.duration_s();

  bbx::sim::DeviceModel sim(scenario, out.seed);
  ScenarioSignals signals(sim, p.keep_latch_log);
  if (p.scenario_serial_uart != 0 && p.scenario_serial_uart != 2)
    throw std::runtime_error("bbx-rig: scenario serial events go to UART0 or UART2");
  if (!(p.bt_baud > 0.0)) throw std::runtime_error("bbx-rig: Bluetooth baud must be positive");
  BoardConfig cfg;
  cfg.lcd_settle_s = p.lcd_settle_s;
  cfg.seed = out.seed;
  cfg.imu_present = p.imu_present;
  cfg.who_am_i = p.who_am_i;
  cfg.device_serial = p.device_serial;
  Board board(cfg, signals);
  board.load_elf(p.elf_path);

  std::mt19937_64 garbage(out.seed ^ 0x6A09E667F3BCC908ull);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (const auto& s : sim.nmea()) {
    std::string bytes = s.text;
    if (p.gps_garbage_fraction > 0.0)
      for (char& c : bytes)
        if (u01(garbage) < p.gps_garbage_fraction) c = static_cast<char>(garbage() & 0xFFu);
    board.queue_uart_input(3, s.t_s, std::move(bytes), static_cast<double>(scenario.gps.baud));
    ++out.nmea_sentences;
    // PPS: a 100 ms pulse at the start of every epoch with a valid fix (u-blox default: rising
    // edge on the UTC second, only while the receiver has a fix), before that epoch's NMEA.
    if (p.gps_pps && s.text.find("RMC,") != std::string::npos && s.text.find(",A,") != std::string::npos) {
      board.queue_pps_level(s.t_epoch_s, true);
      board.queue_pps_level(s.t_epoch_s + 0.1, false);
      ++out.pps_pulses;
    }
  }
  for (const auto& e : sim.events()) {
    if (e.kind == bbx::sim::EventKind::serial) {
      if (p.scenario_serial_uart == 2) board.queue_uart_input(2, e.t_s, e.text, p.bt_baud);
      else board.queue_uart_input(0, e.t_s, e.text, console_baud);
    } else {
      board.queue_keypad_mv(e.t_s, keypad_mv(to_button(e.button)));
      board.queue_keypad_mv(e.t_s + e.hold_s, keypad_mv(Button::none));
    }
    ++out.scenario_events;
  }

  for (const SerialInput& in : p.extra_serial) {
    board.queue_uart_input(0, in.t_s, in.text, in.baud > 0.0 ? in.baud : console_baud);
    ++out.scenario_events;
  }
  for (const SerialInput& in : p.bt_input) {
    board.queue_uart_input(2, in.t_s, in.text, in.baud > 0.0 ? in.baud : p.bt_baud);
    ++out.scenario_events;
  }
  for (const KeyPress& k : p.keys) {
    board.queue_keypad_mv(k.t_s, keypad_mv(k.button));
    board.queue_keypad_mv(k.t_s + k.hold_s, keypad_mv(Button::none));
    ++out.scenario_events;
  }

  StopCondition stop;
  stop.marker_line = p.marker_line;
  stop.duty_begin_prefix = p.duty_begin_prefix;
  stop.duty_end_prefix = p.duty_end_prefix;
  stop.time_limit_s = p.time_limit_s.value_or(out.scenario_duration_s + 300.0);
  out.run = board.run(stop);
  out.counters = board.counters();
  out.signal_timing_mismatches = signals.timing_mismatches();
  out.uart0 = board.uart0_output();
  out.uart2 = board.uart2_output();
  out.lcd_frames = board.lcd().frames();
  out.lcd_violations = board.lcd().violations();
  out.lcd_violation_count = board.lcd().violation_count();
  out.lcd_instructions = board.lcd().instructions();
  out.lcd_data_writes = board.lcd().data_writes();
  out.led_log = board.led_log();
  out.mpu_log = signals.mpu_log();
  out.mag_log = signals.mag_log();
  return out;
}

void write_mpu_log_csv(std::ostream& out, const std::vector<LatchedMpu>& log) {
  out << "t_s,ax_raw,ay_raw,az_raw,temp_raw,gx_raw,gy_raw,gz_raw,accel_fs_code,gyro_fs_code\n";
  char buf[160];
  for (const LatchedMpu& m : log) {
    const MpuReading& r = m.reading;
    std::snprintf(buf, sizeof buf, "%.7f,%d,%d,%d,%d,%d,%d,%d,%d,%d\n", m.t_s, r.accel_raw[0],
                  r.accel_raw[1], r.accel_raw[2], r.temp_raw, r.gyro_raw[0], r.gyro_raw[1],
                  r.gyro_raw[2], m.accel_fs_code, m.gyro_fs_code);
    out << buf;
  }
}

void write_mag_log_csv(std::ostream& out, const std::vector<LatchedMag>& log) {
  out << "t_s,hx_raw,hy_raw,hz_raw,overflow\n";
  char buf[96];
  for (const LatchedMag& m : log) {
    std::snprintf(buf, sizeof buf, "%.7f,%d,%d,%d,%d\n", m.t_s, m.reading.h_raw[0],
                  m.reading.h_raw[1], m.reading.h_raw[2], m.reading.overflow ? 1 : 0);
    out << buf;
  }
}

void write_lcd_frames(std::ostream& out, const std::vector<LcdFrame>& frames) {
  char buf[96];
  for (const LcdFrame& f : frames) {
    std::snprintf(buf, sizeof buf, "t_s=%.6f display=%s backlight=%s\n", f.t_s, f.display_on ? "on" : "off",
                  f.backlight ? "on" : "off");
    out << buf;
    for (const std::string& l : f.lines) out << '|' << l << "|\n";
  }
}

void write_led_log_csv(std::ostream& out, const std::vector<LedEvent>& log) {
  out << "t_s,led,on\n";
  char buf[64];
  for (const LedEvent& e : log) {
    std::snprintf(buf, sizeof buf, "%.6f,%d,%d\n", e.t_s, e.led, e.on ? 1 : 0);
    out << buf;
  }
}

std::string rig_report_json(const RigParams& p, const RigRun& r) {
  nlohmann::ordered_json j;
  j["tool"] = "bbx-rig";
  j["elf"] = p.elf_path;
  j["scenario"] = p.scenario_path;
  j["seed"] = r.seed;
  j["imu_present"] = p.imu_present;
  j["gps_garbage_fraction"] = p.gps_garbage_fraction;
  j["gps_pps"] = p.gps_pps;
  nlohmann::ordered_json extra = nlohmann::ordered_json::array();
  for (const SerialInput& in : p.extra_serial) extra.push_back({{"t_s", in.t_s}, {"text", in.text}});
  j["extra_serial"] = extra;
  nlohmann::ordered_json bt = nlohmann::ordered_json::array();
  for (const SerialInput& in : p.bt_input) bt.push_back({{"t_s", in.t_s}, {"text", in.text}});
  j["bt_input"] = bt;
  j["bt_baud"] = p.bt_baud;
  j["scenario_serial_uart"] = p.scenario_serial_uart;
  nlohmann::ordered_json keys = nlohmann::ordered_json::array();
  for (const KeyPress& k : p.keys) keys.push_back({{"t_s", k.t_s}, {"button", to_string(k.button)}, {"hold_s", k.hold_s}});
  j["keys"] = keys;
  j["stop_reason"] = to_string(r.run.reason);
  j["scenario_duration_s"] = r.scenario_duration_s;
  j["simulated_s"] = r.run.simulated_s;
  j["wall_s"] = r.run.wall_s;
  j["cpu_s"] = r.run.cpu_s;
  j["cycles"] = r.run.cycles;
  j["sleep_cycles"] = r.run.sleep_cycles;
  const DutyStats& d = r.run.duty;
  j["duty"] = {{"begin_line", p.duty_begin_prefix},
               {"end_line", p.duty_end_prefix},
               {"window_s", d.window_s},
               {"window_wall_s", d.window_wall_s},
               {"window_cpu_s", d.window_cpu_s},
               {"awake_s", d.awake_s},
               {"awake_fraction", d.window_s > 0 ? d.awake_s / d.window_s : 0.0},
               {"sample_windows", d.windows},
               {"mean_awake_fraction", d.mean_awake},
               {"p99_awake_fraction", d.p99_awake},
               {"max_awake_fraction", d.max_awake},
               {"max_awake_window", d.max_awake_window},
               {"services", d.services},
               {"mean_int_to_first_sleep_us", d.mean_service_us},
               {"max_int_to_first_sleep_us", d.max_service_us},
               {"mean_int_to_ack_us", d.mean_ack_us},
               {"max_int_to_ack_us", d.max_ack_us}};
  nlohmann::ordered_json worst = nlohmann::ordered_json::array();
  for (const auto& [i, f] : d.worst) worst.push_back({{"period", i}, {"awake_fraction", f}});
  j["duty"]["worst_periods"] = worst;
  const BoardCounters& c = r.counters;
  j["counters"] = {{"i2c_starts", c.i2c_starts},
                   {"i2c_address_nacks", c.i2c_address_nacks},
                   {"i2c_bytes_written", c.i2c_bytes_written},
                   {"i2c_bytes_read", c.i2c_bytes_read},
                   {"mpu_samples", c.mpu_samples},
                   {"mpu_int_status_reads", c.mpu_int_status_reads},
                   {"mag_measurements", c.mag_measurements},
                   {"mag_overruns", c.mag_overruns},
                   {"eeprom_write_cycles", c.eeprom_write_cycles},
                   {"eeprom_busy_nacks", c.eeprom_busy_nacks},
                   {"spi_bytes", c.spi_bytes},
                   {"spi_bytes_unselected", c.spi_bytes_unselected},
                   {"spi_both_selected", c.spi_both_selected},
                   {"spi_mode_errors", c.spi_mode_errors},
                   {"sram_protocol_errors", c.sram_protocol_errors},
                   {"uart0_rx_bytes", c.uart0_rx_bytes},
                   {"uart3_rx_bytes", c.uart3_rx_bytes},
                   {"uart0_tx_bytes", c.uart0_tx_bytes},
                   {"uart_baud_mismatch_bytes", c.uart_baud_mismatch_bytes},
                   {"signal_timing_mismatches", r.signal_timing_mismatches},
                   {"nmea_sentences", r.nmea_sentences}, {"pps_pulses", r.pps_pulses},
                   {"scenario_events", r.scenario_events}};
  nlohmann::ordered_json viol = nlohmann::ordered_json::array();
  for (const LcdViolation& v : r.lcd_violations) {
    if (viol.size() >= 20) break;
    viol.push_back({{"t_s", v.t_s}, {"what", v.what}});
  }
  j["lcd"] = {{"frames", r.lcd_frames.size()},
              {"instructions", r.lcd_instructions},
              {"data_writes", r.lcd_data_writes},
              {"timing_violations", r.lcd_violation_count},
              {"first_violations", viol}};
  j["led_changes"] = r.led_log.size();
  j["uart2_tx_bytes"] = c.uart2_tx_bytes;
  j["uart2_rx_bytes"] = c.uart2_rx_bytes;
  return j.dump(2) + "\n";
}

}  // namespace bbx::rig
