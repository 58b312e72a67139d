// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The simulated black-box board: a real firmware ELF running on simavr's ATmega2560 with the
// virtual chips of HARDWARE.md wired to it (TWI: MPU-9250 0x68, AK8963 0x0C in bypass, 24AA1025
// 0x50/0x54 and 0x51/0x55; SPI: 23LC1024 with CS on D49 = PL0 and D48 = PL1; MPU INT on
// D2 = PE4 = INT4; keypad ladder on A0; UART0 captured; UART0/UART3 fed with paced bytes;
// firmware 2.1 front panel: HD44780 20x4 LCD on port A (D22-D29), four LEDs on PC0-PC3
// (D37-D34), a Bluetooth module on UART2 (captured, fed with paced bytes)).
// Errors (bad ELF, missing simavr peripheral) are thrown as std::runtime_error with context.
#include <bbx/rig/hd44780.hpp>
#include <bbx/rig/signals.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace bbx::rig {

struct BoardConfig {
  std::uint32_t frequency_hz = 16'000'000;  ///< Arduino ELFs carry no .mmcu section
  std::uint64_t seed = 1;                   ///< SRAM power-up contents
  std::uint8_t who_am_i = 0x71;             ///< MPU-9250 WHO_AM_I (0x73 for the thesis's part)
  bool imu_present = true;                  ///< false: nothing answers at 0x68 / 0x0C
  /// Device serial programmed into the internal EEPROM (firmware v2 device record); none: erased
  std::optional<std::uint32_t> device_serial = 1001;
  double eeprom_write_cycle_s = 5e-3;       ///< 24AA1025 T_WC (datasheet maximum)
  int simavr_log_level = 2;                 ///< simavr LOG_ERROR; its messages go to stderr
  double lcd_settle_s = 0.05;               ///< an LCD screen unchanged this long is a frame
};

/// One LED level change (firmware/README.md "LEDs": LED 1-4 on PC0-PC3 = D37-D34, active high).
struct LedEvent {
  double t_s = 0.0;
  int led = 0;  ///< 1..4
  bool on = false;
};

enum class StopReason { marker, time_limit, firmware_done, firmware_crashed };

struct StopCondition {
  std::string marker_line = "#[end]#";  ///< stop after UART0 prints this line (empty: never)
  double time_limit_s = 300.0;          ///< simulated seconds
  /// Duty statistics are collected between a UART0 line starting with duty_begin_prefix and one
  /// starting with duty_end_prefix (empty begin: from reset; empty end: to the stop).
  std::string duty_begin_prefix;
  std::string duty_end_prefix;
};

/// Cycle statistics of the firmware's work per MPU data-ready period (from simulated cycles).
struct DutyStats {
  std::uint64_t windows = 0;        ///< sample periods measured (INT rise to next INT rise)
  double mean_awake = 0.0;          ///< fraction of each period the core was not sleeping
  double max_awake = 0.0;
  std::uint64_t max_awake_window = 0;  ///< index of that period (0 = first after the window opened)
  double p99_awake = 0.0;
  std::vector<double> periods;  ///< awake fraction of every period, in order
  /// The 10 costliest periods, worst first: (index, awake fraction).
  std::vector<std::pair<std::uint64_t, double>> worst;
  std::uint64_t services = 0;       ///< INT rises followed by a sleep before the next rise
  double mean_service_us = 0.0;     ///< INT rise -> first sleep (firmware may sleep mid-sample)
  double max_service_us = 0.0;
  double awake_s = 0.0;             ///< inside the window: simulated time the core was awake
  double window_s = 0.0;            ///< length of the duty window
  double window_wall_s = 0.0;       ///< host wall-clock time spent simulating the window
  double window_cpu_s = 0.0;        ///< host process CPU time spent simulating the window
  double mean_ack_us = 0.0;         ///< INT rise -> INT_STATUS read (latched INT released)
  double max_ack_us = 0.0;
};

struct RunResult {
  StopReason reason = StopReason::time_limit;
  double simulated_s = 0.0;
  std::uint64_t cycles = 0;
  std::uint64_t sleep_cycles = 0;
  double wall_s = 0.0;
  double cpu_s = 0.0;  ///< host process CPU time of run() (robust to a loaded machine)
  DutyStats duty;
};

/// Traffic and device counters for the rig report.
struct BoardCounters {
  std::uint64_t i2c_starts = 0, i2c_address_nacks = 0, i2c_bytes_written = 0, i2c_bytes_read = 0;
  std::uint64_t mpu_samples = 0, mpu_int_status_reads = 0;
  std::uint64_t mag_measurements = 0, mag_overruns = 0;
  std::uint64_t eeprom_write_cycles = 0, eeprom_busy_nacks = 0;
  std::uint64_t spi_bytes = 0, spi_bytes_unselected = 0, spi_both_selected = 0,
                sram_protocol_errors = 0, spi_mode_errors = 0;
  std::uint64_t uart0_rx_bytes = 0, uart3_rx_bytes = 0, uart0_tx_bytes = 0;
  std::uint64_t uart2_rx_bytes = 0, uart2_tx_bytes = 0;  ///< Bluetooth module (firmware 2.1)
  std::uint64_t uart_baud_mismatch_bytes = 0;  ///< fed while the firmware's UBRR disagreed > 3 %
};

class Board {
 public:
  Board(const BoardConfig& config, SensorSignals& signals);
  ~Board();
  Board(const Board&) = delete;
  Board& operator=(const Board&) = delete;

  /// Loads the ELF (flash, data, EEPROM sections) into the ATmega2560.
  void load_elf(const std::string& path);
  /// Bytes arriving on UART `uart` (0, 2 = Bluetooth module, or 3) from t_s on, one byte per 11 bit times at `baud`
  /// (simavr's receive pacing), after anything queued before.
  void queue_uart_input(int uart, double t_s, std::string bytes, double baud);
  /// Keypad: A0 voltage from t_s on (millivolts).
  void queue_keypad_mv(double t_s, int millivolts);
  /// GPS receiver PPS output on D3 (PE5 = INT5): level from t_s on.
  void queue_pps_level(double t_s, bool high);

  RunResult run(const StopCondition& stop);

  [[nodiscard]] const std::string& uart0_output() const;
  /// What the firmware sent to the Bluetooth module (UART2).
  [[nodiscard]] const std::string& uart2_output() const;
  /// The LCD controller on port A (frames, timing violations); run() commits the last frame.
  [[nodiscard]] const Hd44780& lcd() const;
  [[nodiscard]] const std::vector<LedEvent>& led_log() const;
  [[nodiscard]] BoardCounters counters() const;
  [[nodiscard]] const std::vector<std::uint8_t>& sram(int chip) const;
  [[nodiscard]] const std::vector<std::uint8_t>& eeprom(int chip) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

[[nodiscard]] const char* to_string(StopReason r);

}  // namespace bbx::rig
