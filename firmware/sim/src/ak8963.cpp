// SPDX-License-Identifier: GPL-3.0-or-later
#include <bbx/rig/ak8963.hpp>

namespace bbx::rig {
namespace {
constexpr std::uint8_t r_wia = 0x00, r_info = 0x01, r_st1 = 0x02, r_hxl = 0x03, r_hzh = 0x08,
                       r_st2 = 0x09, r_cntl1 = 0x0A, r_cntl2 = 0x0B, r_astc = 0x0C,
                       r_asax = 0x10, r_asaz = 0x12;
constexpr std::uint8_t st1_drdy = 0x01, st1_dor = 0x02, st2_hofl = 0x08, st2_bitm = 0x10;
constexpr std::uint8_t mode_power_down = 0x0, mode_single = 0x1, mode_cont1 = 0x2,
                       mode_cont2 = 0x6, mode_self_test = 0x8, mode_fuse_rom = 0xF;
constexpr std::uint8_t reg_count = 0x13;
}  // namespace

Ak8963::Ak8963(SensorSignals& signals, const Mpu9250& gate) : signals_(signals), gate_(gate) {
  reset_registers();
}

void Ak8963::reset_registers() {
  reg_.fill(0);
  reg_[r_wia] = 0x48;
  reg_[r_info] = 0x9A;  // device information: AKM leaves it unspecified; any constant will do
  protected_ = false;
  pending_.reset();
  next_meas_s_.reset();
}

void Ak8963::advance_to(double t_s) {
  while (next_meas_s_ && *next_meas_s_ <= t_s) finish_measurement(*next_meas_s_);
}

void Ak8963::finish_measurement(double t_s) {
  const std::uint8_t m = mode();
  const bool self = m == mode_self_test && (reg_[r_astc] & 0x40) != 0;
  const bool bits16 = (reg_[r_cntl1] & 0x10) != 0;
  Measurement meas{signals_.mag_sample(t_s, MagConfig{bits16, self, reg_[r_cntl1], reg_[r_astc]}), bits16};
  ++measurements_;
  if (m == mode_cont1 || m == mode_cont2) {
    next_meas_s_ = *next_meas_s_ + (m == mode_cont1 ? 1.0 / 8.0 : 1.0 / 100.0);
  } else {
    next_meas_s_.reset();  // single and self-test modes return to power-down (6.4.3.1, 6.4.5)
    reg_[r_cntl1] = static_cast<std::uint8_t>(reg_[r_cntl1] & 0xF0);
  }
  if (protected_) {
    if (pending_) ++overruns_;
    pending_ = meas;
    return;
  }
  store(meas);
}

void Ak8963::store(const Measurement& m) {
  if ((reg_[r_st1] & st1_drdy) != 0) {
    reg_[r_st1] |= st1_dor;  // previous data never read: skipped
    ++overruns_;
  }
  for (std::uint8_t i = 0; i < 3; ++i) {
    const auto u = static_cast<std::uint16_t>(m.reading.h_raw[i]);
    reg_[r_hxl + 2u * i] = static_cast<std::uint8_t>(u & 0xFFu);
    reg_[r_hxl + 2u * i + 1u] = static_cast<std::uint8_t>(u >> 8);
  }
  reg_[r_st2] = static_cast<std::uint8_t>((m.reading.overflow ? st2_hofl : 0) |
                                          (m.bits16 ? st2_bitm : 0));
  reg_[r_st1] |= st1_drdy;
}

void Ak8963::write_register(std::uint8_t r, std::uint8_t v, double t_s) {
  if (r == r_cntl1) {
    reg_[r] = static_cast<std::uint8_t>(v & 0x1F);
    const std::uint8_t m = v & 0x0F;
    if (m == mode_single || m == mode_self_test) {
      next_meas_s_ = t_s + measurement_s;
    } else if (m == mode_cont1 || m == mode_cont2) {
      next_meas_s_ = t_s + (m == mode_cont1 ? 1.0 / 8.0 : 1.0 / 100.0);
    } else {
      next_meas_s_.reset();  // power-down, fuse ROM, external trigger (no TRG pin)
    }
    (void)mode_power_down;
    notify(t_s);
    return;
  }
  if (r == r_cntl2) {
    if ((v & 0x01) != 0) {  // SRST
      reset_registers();
      notify(t_s);
    }
    return;
  }
  if (r == r_astc) {
    reg_[r] = static_cast<std::uint8_t>(v & 0x40);
    notify(t_s);
    return;
  }
  if (r == 0x0F) { reg_[r] = v; return; }  // I2CDIS: stored; disabling I2C is not modelled
  // WIA, INFO, ST1, data, ST2 and the fuse ROM are read-only; TS1/TS2 must not be written.
}

void Ak8963::notify(double t_s) {
  const bool self = mode() == mode_self_test && (reg_[r_astc] & 0x40) != 0;
  signals_.mag_config_written(
      t_s, MagConfig{(reg_[r_cntl1] & 0x10) != 0, self, reg_[r_cntl1], reg_[r_astc]});
}

std::uint8_t Ak8963::read_register(std::uint8_t r) {
  if (r >= r_asax && r <= r_asaz) {
    if (mode() != mode_fuse_rom) return 0;
    return signals_.mag_asa()[static_cast<std::size_t>(r - r_asax)];
  }
  const std::uint8_t v = reg_[r];
  if (r >= r_hxl && r <= r_hzh) {
    protected_ = true;
    reg_[r_st1] = static_cast<std::uint8_t>(reg_[r_st1] & ~(st1_drdy | st1_dor));
  } else if (r == r_st2) {
    reg_[r_st1] = static_cast<std::uint8_t>(reg_[r_st1] & ~(st1_drdy | st1_dor));
    protected_ = false;
    if (pending_) {
      store(*pending_);
      pending_.reset();
    }
  }
  return v;
}

bool Ak8963::start(std::uint8_t, bool read, double) {
  expect_pointer_ = !read;
  return true;
}

bool Ak8963::write(std::uint8_t byte, double t_s) {
  if (expect_pointer_) {
    pointer_ = static_cast<std::uint8_t>(byte % reg_count);
    expect_pointer_ = false;
    return true;
  }
  write_register(pointer_, byte, t_s);
  pointer_ = static_cast<std::uint8_t>((pointer_ + 1u) % reg_count);
  return true;
}

std::uint8_t Ak8963::read(double) {
  const std::uint8_t v = read_register(pointer_);
  pointer_ = static_cast<std::uint8_t>((pointer_ + 1u) % reg_count);
  return v;
}

void Ak8963::stop(double) { expect_pointer_ = false; }

}  // namespace bbx::rig
