// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Hitachi HD44780U character LCD controller driving a 20x4 panel, seen from its pins (datasheet
// ADE-207-272(Z) rev 0.0: Table 6 instructions and execution times, "Bus Timing Characteristics"
// write operation at VCC 4.5-5.5 V, Figures 23/24 "Initializing by Instruction"). The model turns
// the firmware's pin writes into the 4 x 20 text on the glass and reports every timing violation:
// E pulse width, E cycle, RS/RW setup, data setup and hold, an instruction sent while the
// controller is still busy, and the power-on waits of the initialisation by instruction.
// DB0-DB3 are not wired (4-bit board): while the controller is in 8-bit mode they read as 0.
// Write-only: R/W high is reported (the board never reads the busy flag).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace bbx::rig {

/// One screen as the eye sees it: 4 lines of 20 characters (UTF-8; ROM A00 glyphs 0x7E/0x7F are
/// the arrows "→"/"←", 0x5C is "¥", codes without an ASCII look-alike are "?").
struct LcdFrame {
  double t_s = 0.0;  ///< when the screen became this (the last character written)
  std::array<std::string, 4> lines;
  bool display_on = false;  ///< Display on/off control D (off: the glass is blank)
  bool backlight = false;
  [[nodiscard]] std::string text() const;  ///< the four lines joined by '\n'
};

struct LcdViolation {
  double t_s = 0.0;
  std::string what;
};

struct Hd44780Timing {
  double exec_s = 37e-6;          ///< Table 6 at fOSC 270 kHz (most instructions, data write)
  double exec_home_s = 1.52e-3;   ///< clear display, return home
  double power_on_wait_s = 15e-3; ///< Figure 24: > 15 ms after VCC rises to 4.5 V
  double first_wait_s = 4.1e-3;   ///< after the first function set (8-bit)
  double second_wait_s = 100e-6;  ///< after the second
  double t_cyc_e_s = 500e-9;      ///< enable cycle time
  double pw_eh_s = 230e-9;        ///< enable pulse width (high)
  double t_as_s = 40e-9;          ///< RS, R/W setup before E rises
  double t_dsw_s = 80e-9;         ///< data setup before E falls
  double t_h_s = 10e-9;           ///< data and address hold after E falls
};

class Hd44780 {
 public:
  enum class Pin { rs, rw, e, d4, d5, d6, d7, backlight };
  /// settle_s: a screen is kept as a frame once it stayed unchanged that long (a redraw spread
  /// over several 10 ms ticks is one frame, not one per character).
  explicit Hd44780(double settle_s = 0.05, Hd44780Timing timing = {});

  /// A pin changed level at t_s (seconds since power-on; never decreasing).
  void pin(double t_s, Pin p, bool level);
  /// Commits the screen shown at t_s as the last frame (end of a run).
  void finish(double t_s);

  [[nodiscard]] LcdFrame screen() const;  ///< what the glass shows now
  [[nodiscard]] const std::vector<LcdFrame>& frames() const { return frames_; }
  [[nodiscard]] const std::vector<LcdViolation>& violations() const { return violations_; }
  [[nodiscard]] std::uint64_t violation_count() const { return violation_count_; }
  [[nodiscard]] std::uint64_t instructions() const { return instructions_; }
  [[nodiscard]] std::uint64_t data_writes() const { return data_writes_; }
  [[nodiscard]] bool four_bit() const { return !eight_bit_; }

 private:
  void e_rise(double t);
  void e_fall(double t);
  void execute(double t, bool rs, std::uint8_t byte);
  void instruction(double t, std::uint8_t b);
  void write_data(std::uint8_t b);
  void step_address(bool increment);
  void changed(double t);
  void violation(double t, std::string what);
  [[nodiscard]] std::uint8_t data_nibble() const;

  double settle_s_;
  Hd44780Timing tm_;
  std::array<bool, 8> level_{};
  std::array<double, 8> changed_at_{};
  double e_rise_at_ = -1.0, e_fall_at_ = -1.0;
  bool e_setup_ok_ = true;
  double busy_until_ = 0.0;
  bool lost_ = false;  // the transfer in progress began while busy: ignored by the controller
  bool eight_bit_ = true;
  bool high_nibble_next_ = true;
  std::uint8_t high_nibble_ = 0;
  int function_sets_8bit_ = 0;
  bool two_line_ = false;
  bool display_on_ = false, increment_ = true, shift_ = false, cgram_ = false;
  std::uint8_t ac_ = 0;
  int shift_offset_ = 0;
  std::array<std::uint8_t, 128> ddram_{};
  std::array<std::uint8_t, 64> cgram_mem_{};
  std::string shown_;  // text() of screen(), to detect changes
  double shown_since_ = 0.0;
  std::vector<LcdFrame> frames_;
  LcdFrame pending_;
  std::vector<LcdViolation> violations_;
  std::uint64_t violation_count_ = 0, instructions_ = 0, data_writes_ = 0;
};

}  // namespace bbx::rig
