// SPDX-License-Identifier: GPL-3.0-or-later
// bbx-rig: run the real firmware ELF against a scenario and capture what it prints on UART0.
//   bbx-rig --elf firmware/build/blackbox.elf --scenario S.json [--seed N] -o dump.txt
#include <bbx/rig/rig_run.hpp>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <exception>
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
  std::vector<std::string> serial_specs;
  app.add_option("--serial", serial_specs,
                 "extra UART0 input T:TEXT (seconds, then text; \\n is a line feed), repeatable");
  CLI11_PARSE(app, argc, argv);
  p.gps_pps = !no_pps;
  if (device_serial < 0) p.device_serial.reset();
  else p.device_serial = static_cast<std::uint32_t>(device_serial);
  for (const std::string& spec : serial_specs) {
    const auto colon = spec.find(':');
    bbx::rig::SerialInput in;
    try {
      if (colon == std::string::npos) throw std::invalid_argument("no ':'");
      in.t_s = std::stod(spec.substr(0, colon));
    } catch (const std::exception&) {
      fmt::print(stderr, "bbx-rig: --serial '{}': expected T:TEXT\n", spec);
      return 1;
    }
    for (std::size_t i = colon + 1; i < spec.size(); ++i) {
      if (spec[i] == '\\' && i + 1 < spec.size() && spec[i + 1] == 'n') {
        in.text.push_back('\n');
        ++i;
      } else {
        in.text.push_back(spec[i]);
      }
    }
    p.extra_serial.push_back(std::move(in));
  }
  if (*seed_opt) p.seed = seed;
  if (*limit_opt) p.time_limit_s = time_limit_s;
  p.who_am_i = static_cast<std::uint8_t>(who_am_i);
  p.keep_latch_log = !mpu_log_path.empty() || !mag_log_path.empty();

  try {
    const bbx::rig::RigRun r = bbx::rig::run_rig(p);
    std::ofstream out(output_path, std::ios::binary);
    out << r.uart0;
    if (!out) throw std::runtime_error("cannot write " + output_path);
    const auto write_csv = [](const std::string& path, const auto& writer) {
      if (path.empty()) return;
      std::ofstream f(path);
      writer(f);
      if (!f) throw std::runtime_error("cannot write " + path);
    };
    write_csv(mpu_log_path, [&](std::ostream& f) { bbx::rig::write_mpu_log_csv(f, r.mpu_log); });
    write_csv(mag_log_path, [&](std::ostream& f) { bbx::rig::write_mag_log_csv(f, r.mag_log); });
    if (!report_path.empty()) {
      std::ofstream rep(report_path);
      rep << bbx::rig::rig_report_json(p, r);
      if (!rep) throw std::runtime_error("cannot write " + report_path);
    }
    const auto& d = r.run.duty;
    fmt::print(stderr,
               "bbx-rig: stop={} simulated={:.3f} s wall={:.2f} s cpu={:.2f} s; duty window "
               "{:.3f} s simulated in {:.2f} s wall / {:.2f} s cpu, core awake {:.1f} % "
               "(per sample mean {:.1f} %, p99 {:.1f} %, max {:.1f} % in period {})\n",
               bbx::rig::to_string(r.run.reason), r.run.simulated_s, r.run.wall_s, r.run.cpu_s,
               d.window_s, d.window_wall_s, d.window_cpu_s,
               d.window_s > 0 ? 100.0 * d.awake_s / d.window_s : 0.0, 100.0 * d.mean_awake,
               100.0 * d.p99_awake, 100.0 * d.max_awake, d.max_awake_window);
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
