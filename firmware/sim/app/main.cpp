// SPDX-License-Identifier: GPL-3.0-or-later
// bbx-rig: run the real firmware ELF against a scenario and capture what it prints on UART0.
//   bbx-rig --elf firmware/build/blackbox.elf --scenario S.json [--seed N] -o dump.txt
#include <bbx/rig/cli_specs.hpp>
#include <bbx/rig/rig_run.hpp>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <exception>
#include <filesystem>
#include <fstream>

int main(int argc, char** argv) {
  CLI::App app{"Run the bbx firmware ELF on simavr with virtual sensors driven by a scenario"};
  bbx::rig::RigParams p;
  std::string output_path, report_path;
  std::uint64_t seed = 0;
  double time_limit_s = 0.0;
  int who_am_i = p.who_am_i;
  app.add_option("--elf", p.elf_path, "firmware ELF (atmega2560, 16 MHz)")->required()->check(CLI::ExistingFile);
  app.add_option("--scenario", p.scenario_path, "scenario JSON (docs/scenarios.md)")->required()->check(CLI::ExistingFile);
  auto* seed_opt = app.add_option("--seed", seed, "noise seed (default: the scenario's)");
  app.add_option("-o,--output", output_path, "UART0 capture (the dump)")->required();
  app.add_option("--report", report_path, "run report JSON (figures, counters)");
  std::string mpu_log_path, mag_log_path;
  app.add_option("--mpu-log", mpu_log_path, "CSV of every MPU data-ready tick (scenario time, raw registers)");
  app.add_option("--mag-log", mag_log_path, "CSV of every AK8963 measurement (scenario time, raw)");
  auto* limit_opt = app.add_option("--time-limit", time_limit_s, "simulated seconds (default: scenario + 300)");
  app.add_option("--marker", p.marker_line, "stop after this UART0 line")->capture_default_str();
  app.add_flag("!--no-imu", p.imu_present, "fault: MPU-9250/AK8963 absent from the bus");
  app.add_option("--gps-garbage", p.gps_garbage_fraction, "fault: fraction of UART3 bytes replaced by noise")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str();
  bool no_pps = false;
  app.add_flag("--no-pps", no_pps, "no GPS PPS pulse on D3 (receiver without PPS wired)");
  std::int64_t device_serial = 1001;
  app.add_option("--device-serial", device_serial,
                 "serial programmed in the internal EEPROM (-1: erased, not programmed)")
      ->check(CLI::Range(-1LL, 2147483647LL))->capture_default_str();
  app.add_option("--who-am-i", who_am_i, "MPU WHO_AM_I value")->check(CLI::Range(0, 255))->capture_default_str();
  std::vector<std::string> serial_specs, bt_specs, key_specs;
  app.add_option("--serial", serial_specs,
                 "extra UART0 input T:TEXT (seconds, then text; \\n is a line feed), repeatable");
  app.add_option("--bt", bt_specs, "Bluetooth module -> UART2 input T:TEXT, repeatable");
  app.add_option("--bt-baud", p.bt_baud, "UART2 line rate of the module")->capture_default_str();
  app.add_option("--scenario-serial-uart", p.scenario_serial_uart, "UART of the scenario's serial events (0 or 2)")
      ->check(CLI::IsMember({0, 2}))->capture_default_str();
  app.add_option("--key", key_specs, "keypad press T:BUTTON[:HOLD_S] (select up down left right), repeatable");
  std::string bt_out_path, lcd_path, led_path;
  app.add_option("--bt-out", bt_out_path, "what the firmware sent to the Bluetooth module (UART2)");
  app.add_option("--lcd-log", lcd_path, "every LCD screen (frame) with its time, as text");
  app.add_option("--lcd-settle", p.lcd_settle_s, "seconds a screen must stay unchanged to be a frame")
      ->capture_default_str();
  app.add_option("--led-log", led_path, "CSV of every LED change (t_s,led,on)");
  std::string duty_path;
  app.add_option("--duty-csv", duty_path, "CSV of the core's awake fraction in every sample period");
  CLI11_PARSE(app, argc, argv);
  p.gps_pps = !no_pps;
  if (device_serial < 0) p.device_serial.reset();
  else p.device_serial = static_cast<std::uint32_t>(device_serial);
  for (const auto& [specs, dest] : {std::pair{&serial_specs, &p.extra_serial}, std::pair{&bt_specs, &p.bt_input}})
    for (const std::string& spec : *specs) {
      const auto in = bbx::rig::parse_timed_text(spec);
      if (!in) {
        fmt::print(stderr, "bbx-rig: '{}': expected T:TEXT\n", spec);
        return 1;
      }
      dest->push_back(*in);
    }
  for (const std::string& spec : key_specs) {
    const auto k = bbx::rig::parse_key_press(spec);
    if (!k) {
      fmt::print(stderr, "bbx-rig: --key '{}': expected T:BUTTON[:HOLD_S]\n", spec);
      return 1;
    }
    p.keys.push_back(*k);
  }
  if (*seed_opt) p.seed = seed;
  if (*limit_opt) p.time_limit_s = time_limit_s;
  p.who_am_i = static_cast<std::uint8_t>(who_am_i);
  p.keep_latch_log = !mpu_log_path.empty() || !mag_log_path.empty();

  try {
    const bbx::rig::RigRun r = bbx::rig::run_rig(p);
    // Each output appears complete or not at all: written beside, then renamed over.
    const auto write_output = [](const std::string& path, const auto& writer) {
      if (path.empty()) return;
      const std::string partial = path + ".partial";
      {
        std::ofstream f(partial, std::ios::binary);
        writer(f);
        if (!f.flush()) throw std::runtime_error("cannot write " + partial);
      }
      std::filesystem::rename(partial, path);
    };
    write_output(output_path, [&](std::ostream& f) { f << r.uart0; });
    write_output(mpu_log_path, [&](std::ostream& f) { bbx::rig::write_mpu_log_csv(f, r.mpu_log); });
    write_output(mag_log_path, [&](std::ostream& f) { bbx::rig::write_mag_log_csv(f, r.mag_log); });
    write_output(bt_out_path, [&](std::ostream& f) { f << r.uart2; });
    write_output(lcd_path, [&](std::ostream& f) { bbx::rig::write_lcd_frames(f, r.lcd_frames); });
    write_output(led_path, [&](std::ostream& f) { bbx::rig::write_led_log_csv(f, r.led_log); });
    write_output(duty_path, [&](std::ostream& f) {
      f << "period,awake_fraction\n";
      for (std::size_t i = 0; i < r.run.duty.periods.size(); ++i) f << i << ',' << r.run.duty.periods[i] << '\n';
    });
    write_output(report_path, [&](std::ostream& f) { f << bbx::rig::rig_report_json(p, r); });
    const auto& d = r.run.duty;
    fmt::print(stderr,
               "bbx-rig: stop={} simulated={:.3f} s wall={:.2f} s cpu={:.2f} s; duty window "
               "{:.3f} s simulated in {:.2f} s wall / {:.2f} s cpu, core awake {:.1f} % "
               "(per sample mean {:.1f} %, p99 {:.1f} %, max {:.1f} % in period {}); LCD timing "
               "violations {}\n",
               bbx::rig::to_string(r.run.reason), r.run.simulated_s, r.run.wall_s, r.run.cpu_s,
               d.window_s, d.window_wall_s, d.window_cpu_s,
               d.window_s > 0 ? 100.0 * d.awake_s / d.window_s : 0.0, 100.0 * d.mean_awake,
               100.0 * d.p99_awake, 100.0 * d.max_awake, d.max_awake_window, r.lcd_violation_count);
    switch (r.run.reason) {
      case bbx::rig::StopReason::marker: return 0;
      case bbx::rig::StopReason::time_limit: return 2;
      case bbx::rig::StopReason::firmware_done: return 3;
      case bbx::rig::StopReason::firmware_crashed: return 4;
    }
    return 0;
  } catch (const std::exception& e) {
    fmt::print(stderr, "bbx-rig: {}\n", e.what());
    return 1;
  }
}
