// SPDX-License-Identifier: GPL-3.0-or-later
#include <bbx/rig/mpu9250.hpp>

#include <cmath>

namespace bbx::rig {
namespace {
constexpr std::uint8_t pwr_sleep = 0x40, pwr_h_reset = 0x80;
constexpr std::uint8_t pin_actl = 0x80, pin_latch = 0x20, pin_anyrd_2clear = 0x10,
                       pin_bypass = 0x02;
constexpr std::uint8_t raw_rdy = 0x01;
constexpr std::uint8_t user_i2c_mst_en = 0x20;

void put_be16(std::array<std::uint8_t, 128>& reg, std::uint8_t at, std::int16_t v) {
  const auto u = static_cast<std::uint16_t>(v);
  reg[at] = static_cast<std::uint8_t>(u >> 8);
  reg[at + 1u] = static_cast<std::uint8_t>(u & 0xFFu);
}

bool read_only(std::uint8_t r) {
  return (r >= mpu_reg::int_status && r <= 0x60) || r == 0x72 || r == 0x73 ||
         r == mpu_reg::who_am_i;
}
}  // namespace

Mpu9250::Mpu9250(SensorSignals& signals, std::uint8_t who_am_i)
    : signals_(signals), who_am_i_(who_am_i) {
  reset_registers();
  next_tick_s_ = next_tick_after(0.0);
  signals_.mpu_config_written(0.0, config());  // the power-on register values, from t = 0
}

void Mpu9250::reset_registers() {
  reg_.fill(0);
  reg_[mpu_reg::pwr_mgmt_1] = 0x01;  // register map 4: reset value of register 107
  reg_[mpu_reg::who_am_i] = who_am_i_;
  const auto st = signals_.mpu_self_test_codes();
  for (std::uint8_t i = 0; i < 3; ++i) {
    reg_[i] = st[i];             // SELF_TEST_X/Y/Z_GYRO
    reg_[0x0Du + i] = st[3u + i];  // SELF_TEST_X/Y/Z_ACCEL
  }
  pulse_active_ = false;
  pulse_end_s_.reset();
}

double Mpu9250::sample_rate_hz() const {
  const int fchoice_b = reg_[mpu_reg::gyro_config] & 0x03;
  const int dlpf = reg_[mpu_reg::config] & 0x07;
  if (fchoice_b != 0) return 32000.0;
  if (dlpf == 0 || dlpf == 7) return 8000.0;
  return 1000.0 / (1.0 + static_cast<double>(reg_[mpu_reg::smplrt_div]));
}

double Mpu9250::next_tick_after(double t_s) const {
  const bool divided = (reg_[mpu_reg::gyro_config] & 0x03) == 0 &&
                       (reg_[mpu_reg::config] & 0x07) != 0 && (reg_[mpu_reg::config] & 0x07) != 7;
  const double internal_hz = divided ? 1000.0 : sample_rate_hz();
  const std::uint64_t d = divided ? 1u + reg_[mpu_reg::smplrt_div] : 1u;
  // Internal samples at k / internal_hz; a tolerance keeps a tick at exactly t_s "passed".
  const auto k = static_cast<std::uint64_t>(std::floor(t_s * internal_hz + 1e-6));
  const std::uint64_t next = (k / d + 1u) * d;
  return static_cast<double>(next) / internal_hz;
}

MpuConfig Mpu9250::config() const {
  MpuConfig c;
  c.accel_fs_code = (reg_[mpu_reg::accel_config] >> 3) & 0x03;
  c.gyro_fs_code = (reg_[mpu_reg::gyro_config] >> 3) & 0x03;
  c.dlpf_cfg = reg_[mpu_reg::config] & 0x07;
  c.gyro_fchoice_b = reg_[mpu_reg::gyro_config] & 0x03;
  c.accel_dlpf_cfg = reg_[mpu_reg::accel_config2] & 0x07;
  c.accel_fchoice_b = (reg_[mpu_reg::accel_config2] & 0x08) != 0;
  c.accel_self_test_xyz = static_cast<std::uint8_t>(reg_[mpu_reg::accel_config] >> 5);
  c.gyro_self_test_xyz = static_cast<std::uint8_t>(reg_[mpu_reg::gyro_config] >> 5);
  c.sample_rate_hz = sample_rate_hz();
  for (std::uint8_t i = 0; i < 5; ++i) c.raw[i] = reg_[mpu_reg::smplrt_div + i];
  return c;
}

bool Mpu9250::bypass_active() const {
  return (reg_[mpu_reg::int_pin_cfg] & pin_bypass) != 0 &&
         (reg_[mpu_reg::user_ctrl] & user_i2c_mst_en) == 0;
}

bool Mpu9250::int_pin_high() const {
  const std::uint8_t cfg = reg_[mpu_reg::int_pin_cfg];
  const bool asserted = (cfg & pin_latch) != 0
                            ? (reg_[mpu_reg::int_status] & reg_[mpu_reg::int_enable] & raw_rdy) != 0
                            : pulse_active_;
  return (cfg & pin_actl) != 0 ? !asserted : asserted;
}

std::optional<double> Mpu9250::next_event_s() const {
  std::optional<double> next;
  if ((reg_[mpu_reg::pwr_mgmt_1] & pwr_sleep) == 0) next = next_tick_s_;
  if (pulse_end_s_ && (!next || *pulse_end_s_ < *next)) next = pulse_end_s_;
  return next;
}

void Mpu9250::advance_to(double t_s) {
  for (;;) {
    const auto next = next_event_s();
    if (!next || *next > t_s) return;
    if (pulse_end_s_ && *pulse_end_s_ <= *next) {
      pulse_active_ = false;
      pulse_end_s_.reset();
      continue;
    }
    latch_sample(next_tick_s_);
    next_tick_s_ = next_tick_after(next_tick_s_);
  }
}

void Mpu9250::latch_sample(double t_s) {
  const MpuReading r = signals_.mpu_sample(t_s, config());
  for (std::uint8_t i = 0; i < 3; ++i) {
    put_be16(reg_, static_cast<std::uint8_t>(mpu_reg::accel_xout_h + 2u * i), r.accel_raw[i]);
    put_be16(reg_, static_cast<std::uint8_t>(0x43u + 2u * i), r.gyro_raw[i]);
  }
  put_be16(reg_, 0x41, r.temp_raw);
  reg_[mpu_reg::int_status] |= raw_rdy;
  if ((reg_[mpu_reg::int_pin_cfg] & pin_latch) == 0 && (reg_[mpu_reg::int_enable] & raw_rdy) != 0) {
    pulse_active_ = true;
    pulse_end_s_ = t_s + int_pulse_s;
  }
  last_sample_s_ = t_s;
  ++samples_;
}

void Mpu9250::write_register(std::uint8_t r, std::uint8_t v, double t_s) {
  if (read_only(r)) return;
  if (r == mpu_reg::pwr_mgmt_1 && (v & pwr_h_reset) != 0) {
    reset_registers();
    next_tick_s_ = next_tick_after(t_s);
    ++config_writes_;
    signals_.mpu_config_written(t_s, config());
    return;
  }
  reg_[r] = v;
  if (r == mpu_reg::user_ctrl) reg_[r] &= 0xF8;  // FIFO/I2C_MST/SIG_COND resets self-clear
  if (r == 0x68) reg_[r] = 0;                     // SIGNAL_PATH_RESET self-clears
  if ((r >= mpu_reg::smplrt_div && r <= mpu_reg::accel_config2) || r == mpu_reg::pwr_mgmt_1) {
    next_tick_s_ = next_tick_after(t_s);  // new rate (or wake-up): the next tick of its grid
    ++config_writes_;
    if (r != mpu_reg::pwr_mgmt_1) signals_.mpu_config_written(t_s, config());
  }
}

std::uint8_t Mpu9250::read_register(std::uint8_t r) {
  const std::uint8_t v = snapshot_[r];
  if (r == mpu_reg::int_status) {
    ++int_status_reads_;
    reg_[mpu_reg::int_status] &= static_cast<std::uint8_t>(~v);  // clear what was reported
  } else if ((reg_[mpu_reg::int_pin_cfg] & pin_anyrd_2clear) != 0) {
    reg_[mpu_reg::int_status] = 0;
  }
  return v;
}

bool Mpu9250::start(std::uint8_t, bool read, double) {
  reading_ = read;
  expect_pointer_ = !read;
  if (read) snapshot_ = reg_;
  return true;
}

bool Mpu9250::write(std::uint8_t byte, double t_s) {
  if (reading_) return false;
  if (expect_pointer_) {
    pointer_ = byte & 0x7F;
    expect_pointer_ = false;
    return true;
  }
  write_register(pointer_, byte, t_s);
  pointer_ = static_cast<std::uint8_t>((pointer_ + 1u) & 0x7Fu);
  return true;
}

std::uint8_t Mpu9250::read(double) {
  const std::uint8_t v = read_register(pointer_);
  pointer_ = static_cast<std::uint8_t>((pointer_ + 1u) & 0x7Fu);
  return v;
}

void Mpu9250::stop(double) { reading_ = false; expect_pointer_ = false; }

}  // namespace bbx::rig
