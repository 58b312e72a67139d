// SPDX-License-Identifier: GPL-3.0-or-later
#include <bbx/rig/hd44780.hpp>

#include <cstdio>

namespace bbx::rig {
namespace {

constexpr std::size_t max_kept_violations = 1000;
constexpr int cols = 20;
constexpr int line_chars = 40;  // one DDRAM line in 2-line mode (0x00-0x27, 0x40-0x67)

std::size_t idx(Hd44780::Pin p) { return static_cast<std::size_t>(p); }

// Character ROM A00 (datasheet Table 4): ASCII for 0x20-0x7D except 0x5C.
std::string glyph(std::uint8_t c) {
  if (c == 0x5C) return "¥";
  if (c == 0x7E) return "→";
  if (c == 0x7F) return "←";
  if (c == 0xDF) return "°";
  if (c >= 0x20 && c < 0x7E) return std::string(1, static_cast<char>(c));
  return "?";
}

std::string us(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f us", s * 1e6);
  return b;
}

bool same(const LcdFrame& a, const LcdFrame& b) {
  return a.lines == b.lines && a.display_on == b.display_on && a.backlight == b.backlight;
}

}  // namespace

std::string LcdFrame::text() const { return lines[0] + "\n" + lines[1] + "\n" + lines[2] + "\n" + lines[3]; }

Hd44780::Hd44780(double settle_s, Hd44780Timing timing) : settle_s_(settle_s), tm_(timing) {
  changed_at_.fill(-1.0);
  ddram_.fill(0x20);  // the internal reset clears the display (datasheet "Initializing by Internal Reset")
  pending_ = screen();
  shown_ = pending_.text() + "|0|0";
}

void Hd44780::violation(double t, std::string what) {
  ++violation_count_;
  if (violations_.size() < max_kept_violations) violations_.push_back({t, std::move(what)});
}

std::uint8_t Hd44780::data_nibble() const {
  return static_cast<std::uint8_t>((level_[idx(Pin::d4)] ? 1 : 0) | (level_[idx(Pin::d5)] ? 2 : 0) |
                                   (level_[idx(Pin::d6)] ? 4 : 0) | (level_[idx(Pin::d7)] ? 8 : 0));
}

void Hd44780::pin(double t, Pin p, bool level) {
  const std::size_t i = idx(p);
  if (level_[i] == level) return;
  if (p != Pin::e && p != Pin::backlight) {
    if (e_fall_at_ >= 0.0 && !level_[idx(Pin::e)] && t - e_fall_at_ < tm_.t_h_s)
      violation(t, "hold: a bus line changed " + us(t - e_fall_at_) + " after E fell (tH/tAH 10 ns)");
    if (level_[idx(Pin::e)] && (p == Pin::rs || p == Pin::rw)) e_setup_ok_ = false;
  }
  level_[i] = level;
  changed_at_[i] = t;
  if (p == Pin::e) {
    if (level) e_rise(t);
    else e_fall(t);
  } else if (p == Pin::backlight) {
    changed(t);
  }
}

void Hd44780::e_rise(double t) {
  if (e_rise_at_ >= 0.0 && t - e_rise_at_ < tm_.t_cyc_e_s)
    violation(t, "E cycle " + us(t - e_rise_at_) + " < tcycE 500 ns");
  for (Pin p : {Pin::rs, Pin::rw})
    if (changed_at_[idx(p)] >= 0.0 && t - changed_at_[idx(p)] < tm_.t_as_s)
      violation(t, std::string(p == Pin::rs ? "RS" : "R/W") + " setup " + us(t - changed_at_[idx(p)]) +
                       " < tAS 40 ns");
  if (level_[idx(Pin::rw)]) violation(t, "R/W high: a read cycle (the board only writes)");
  e_setup_ok_ = true;
  const bool starts_transfer = eight_bit_ || high_nibble_next_;
  if (starts_transfer) {
    lost_ = false;
    if (t < tm_.power_on_wait_s) {
      violation(t, "instruction " + us(t) + " after power-on (> 15 ms needed)");
      lost_ = true;
    } else if (t < busy_until_) {
      violation(t, "busy: transfer " + us(busy_until_ - t) + " before the previous instruction finished");
      lost_ = true;
    }
  }
  e_rise_at_ = t;
}

void Hd44780::e_fall(double t) {
  if (t - e_rise_at_ < tm_.pw_eh_s) violation(t, "E high " + us(t - e_rise_at_) + " < PWEH 230 ns");
  if (!e_setup_ok_) violation(t, "RS or R/W changed while E was high");
  for (Pin p : {Pin::d4, Pin::d5, Pin::d6, Pin::d7})
    if (changed_at_[idx(p)] >= 0.0 && t - changed_at_[idx(p)] < tm_.t_dsw_s)
      violation(t, "data setup " + us(t - changed_at_[idx(p)]) + " < tDSW 80 ns");
  e_fall_at_ = t;
  const std::uint8_t nib = data_nibble();
  const bool rs = level_[idx(Pin::rs)];
  if (eight_bit_) {
    execute(t, rs, static_cast<std::uint8_t>(nib << 4));  // DB0-DB3 unwired: 0
  } else if (high_nibble_next_) {
    high_nibble_ = nib;
    high_nibble_next_ = false;
  } else {
    high_nibble_next_ = true;
    execute(t, rs, static_cast<std::uint8_t>(high_nibble_ << 4 | nib));
  }
}

void Hd44780::execute(double t, bool rs, std::uint8_t byte) {
  if (lost_) return;  // reported at E rise; the controller ignores it
  if (level_[idx(Pin::rw)]) return;
  if (rs) {
    ++data_writes_;
    write_data(byte);
    busy_until_ = t + tm_.exec_s;
  } else {
    instruction(t, byte);
  }
  changed(t);
}

void Hd44780::step_address(bool increment) {
  if (cgram_) {
    ac_ = static_cast<std::uint8_t>((ac_ + (increment ? 1 : 63)) & 0x3F);
    return;
  }
  if (!two_line_) {
    ac_ = static_cast<std::uint8_t>(increment ? (ac_ >= 0x4F ? 0 : ac_ + 1) : (ac_ == 0 ? 0x4F : ac_ - 1));
    return;
  }
  if (increment) ac_ = ac_ == 0x27 ? 0x40 : ac_ == 0x67 ? 0x00 : static_cast<std::uint8_t>(ac_ + 1);
  else ac_ = ac_ == 0x00 ? 0x67 : ac_ == 0x40 ? 0x27 : static_cast<std::uint8_t>(ac_ - 1);
}

void Hd44780::write_data(std::uint8_t b) {
  if (cgram_) {
    cgram_mem_[ac_ & 0x3F] = b;
  } else {
    ddram_[ac_ & 0x7F] = b;
    if (shift_) shift_offset_ += increment_ ? 1 : -1;
  }
  step_address(increment_);
}

void Hd44780::instruction(double t, std::uint8_t b) {
  ++instructions_;
  double busy = tm_.exec_s;
  if (b & 0x80) {
    ac_ = b & 0x7F;
    cgram_ = false;
  } else if (b & 0x40) {
    ac_ = b & 0x3F;
    cgram_ = true;
  } else if (b & 0x20) {
    const bool dl8 = (b & 0x10) != 0;
    if (eight_bit_ && dl8) {
      ++function_sets_8bit_;
      if (function_sets_8bit_ == 1) busy = tm_.first_wait_s;
      else if (function_sets_8bit_ == 2) busy = tm_.second_wait_s;
    }
    if (eight_bit_ && !dl8) high_nibble_next_ = true;
    eight_bit_ = dl8;
    two_line_ = (b & 0x08) != 0;
  } else if (b & 0x10) {
    const bool right = (b & 0x04) != 0;
    if (b & 0x08) shift_offset_ += right ? -1 : 1;
    else step_address(right);
  } else if (b & 0x08) {
    display_on_ = (b & 0x04) != 0;
  } else if (b & 0x04) {
    increment_ = (b & 0x02) != 0;
    shift_ = (b & 0x01) != 0;
  } else if (b & 0x02) {
    ac_ = 0;
    cgram_ = false;
    shift_offset_ = 0;
    busy = tm_.exec_home_s;
  } else if (b & 0x01) {
    ddram_.fill(0x20);
    ac_ = 0;
    cgram_ = false;
    increment_ = true;
    shift_offset_ = 0;
    busy = tm_.exec_home_s;
  }
  busy_until_ = t + busy;
}

LcdFrame Hd44780::screen() const {
  LcdFrame f;
  f.display_on = display_on_;
  f.backlight = level_[idx(Pin::backlight)];
  for (int r = 0; r < 4; ++r) {
    std::string& s = f.lines[static_cast<std::size_t>(r)];
    for (int c = 0; c < cols; ++c) {
      std::uint8_t ch = 0x20;
      if (two_line_) {
        int pos = ((r / 2) * cols + c + shift_offset_) % line_chars;
        if (pos < 0) pos += line_chars;
        ch = ddram_[static_cast<std::size_t>(((r % 2) ? 0x40 : 0x00) + pos)];
      } else if (r % 2 == 0) {
        ch = ddram_[static_cast<std::size_t>((r / 2) * cols + c)];  // 1-line mode: rows 1, 3 dark
      }
      s += display_on_ ? glyph(ch) : " ";
    }
  }
  return f;
}

void Hd44780::changed(double t) {
  const LcdFrame now = screen();
  std::string key = now.text() + (now.display_on ? "|1" : "|0") + (now.backlight ? "|1" : "|0");
  if (key == shown_) return;
  if (t - shown_since_ >= settle_s_ && (frames_.empty() || !same(frames_.back(), pending_)))
    frames_.push_back(pending_);
  shown_ = std::move(key);
  pending_ = now;
  pending_.t_s = t;
  shown_since_ = t;
}

void Hd44780::finish(double) {
  if (frames_.empty() || !same(frames_.back(), pending_)) frames_.push_back(pending_);
}

}  // namespace bbx::rig
