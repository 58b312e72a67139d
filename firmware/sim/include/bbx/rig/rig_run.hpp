// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One rig run: scenario (libs/sim) -> stimuli and sensor physics -> firmware ELF on the board ->
// UART0 capture. bbx-rig is a CLI over this.
#include <bbx/rig/board.hpp>
#include <bbx/rig/keypad.hpp>
#include <bbx/rig/scenario_signals.hpp>

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace bbx::rig {

/// Extra console input on top of the scenario's events (e.g. settings such as "M1\n").
struct SerialInput {
  double t_s = 0.0;
  std::string text;
  double baud = 0.0;  ///< line rate of these bytes; 0: the port's (UART0 115200, UART2 bt_baud)
};

/// A keypad press scripted on top of the scenario's button events.
struct KeyPress {
  double t_s = 0.0;
  Button button = Button::select;
  double hold_s = 0.1;  ///< the firmware needs >= 30 ms (two 10 ms samples agreeing)
};

struct RigParams {
  std::string elf_path;
  std::string scenario_path;
  /// Noise seed for libs/sim and the SRAM power-up contents; default: the scenario's seed.
  std::optional<std::uint64_t> seed;
  /// Simulated-time limit; default: scenario duration + 300 s (room for the dump at 115200 Bd).
  std::optional<double> time_limit_s;
  std::string marker_line = "#[end]#";  ///< stop after this UART0 line (docs/dump-format.md)
  bool imu_present = true;              ///< fault: nothing answers at 0x68 / 0x0C
  double gps_garbage_fraction = 0.0;    ///< fault: fraction of UART3 bytes replaced by noise
  bool gps_pps = true;                  ///< GPS PPS pulse on D3 at every epoch with a fix
  std::optional<std::uint32_t> device_serial = 1001;  ///< serial in the internal EEPROM (none: erased)
  std::uint8_t who_am_i = 0x71;         ///< MPU-9250 WHO_AM_I the board reports
  /// Duty figures cover the acquisition: between these firmware console lines (firmware/README.md).
  std::string duty_begin_prefix = "#I acquisition started";
  std::string duty_end_prefix = "#I acquisition ended";
  std::vector<SerialInput> extra_serial;
  /// Bytes the Bluetooth module passes to UART2 (what a phone sends), at bt_baud.
  std::vector<SerialInput> bt_input;
  double bt_baud = 9600.0;  ///< HC-05 data mode default (firmware/README.md "Bluetooth")
  /// UART the scenario's serial events arrive on: 0 (USB console) or 2 (Bluetooth).
  int scenario_serial_uart = 0;
  std::vector<KeyPress> keys;
  double lcd_settle_s = 0.05;  ///< LCD screen unchanged this long = one frame
  bool keep_latch_log = false;  ///< fill RigRun::mpu_log / mag_log
};

struct RigRun {
  RunResult run;
  BoardCounters counters;
  std::uint64_t seed = 0;
  double scenario_duration_s = 0.0;
  std::uint64_t signal_timing_mismatches = 0;
  std::uint64_t nmea_sentences = 0;
  std::uint64_t pps_pulses = 0;
  std::uint64_t scenario_events = 0;
  std::string uart0;  ///< every byte the firmware sent on UART0
  std::string uart2;  ///< every byte the firmware sent to the Bluetooth module
  std::vector<LcdFrame> lcd_frames;
  std::vector<LcdViolation> lcd_violations;  ///< the first 1000
  std::uint64_t lcd_violation_count = 0, lcd_instructions = 0, lcd_data_writes = 0;
  std::vector<LedEvent> led_log;
  std::vector<LatchedMpu> mpu_log;  ///< every MPU data-ready tick (if keep_latch_log)
  std::vector<LatchedMag> mag_log;  ///< every AK8963 measurement (if keep_latch_log)
};

/// The latch logs as CSV (scenario time, raw counts), for checking a dump against what the chips
/// really held.
void write_mpu_log_csv(std::ostream& out, const std::vector<LatchedMpu>& log);
void write_mag_log_csv(std::ostream& out, const std::vector<LatchedMag>& log);
/// LCD frames as text: a header line "t_s=... display=on|off backlight=on|off", then the four
/// lines between '|' (docs in firmware/sim/README.md).
void write_lcd_frames(std::ostream& out, const std::vector<LcdFrame>& frames);
/// LED changes as CSV: t_s,led,on.
void write_led_log_csv(std::ostream& out, const std::vector<LedEvent>& log);

/// Throws std::runtime_error (or bbx::sim::ScenarioError) with the failing file in the message.
[[nodiscard]] RigRun run_rig(const RigParams& params);

/// Self-describing run report (JSON): parameters, figures, counters.
[[nodiscard]] std::string rig_report_json(const RigParams& params, const RigRun& run);

}  // namespace bbx::rig
