#include <bbx/sim/device_model.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>
#include <bbx/sim/dlpf.hpp>
#include <bbx/sim/trajectory.hpp>

#include "random.hpp"
#include "rotation.hpp"

namespace bbx::sim {

namespace {

using Eigen::Vector3d;
constexpr double kDeg = bbx::imu::rad_per_deg;
constexpr double kDt = 1.0 / internal_rate_hz;

std::int16_t to_int16(double counts) {
  const double r = std::nearbyint(counts);  // round half to even (FE_TONEAREST): deterministic
  if (r >= 32767.0) return 32767;
  if (r <= -32768.0) return -32768;
  return static_cast<std::int16_t>(r);
}

/// One bank of DLPFs (codes 0..7) per axis, all fed with the same input.
struct FilterBank {
  std::vector<std::array<Dlpf, 3>> by_code;
  explicit FilterBank(bool accel) {
    for (int c = 0; c < 8; ++c) {
      const DlpfSpec spec = accel ? *accel_dlpf_spec(c) : *gyro_dlpf_spec(c);
      by_code.push_back({Dlpf(spec), Dlpf(spec), Dlpf(spec)});
    }
  }
  void reset(const Vector3d& x) {
    for (auto& f : by_code) {
      for (std::size_t i = 0; i < 3; ++i) f[i].reset(x(static_cast<Eigen::Index>(i)));
    }
  }
  std::array<Vector3d, 8> step(const Vector3d& x) {
    std::array<Vector3d, 8> y;
    for (std::size_t c = 0; c < 8; ++c) {
      for (std::size_t i = 0; i < 3; ++i) {
        y[c](static_cast<Eigen::Index>(i)) = by_code[c][i].step(x(static_cast<Eigen::Index>(i)));
      }
    }
    return y;
  }
};

}  // namespace

struct DeviceModel::Impl {
  Scenario scenario;
  std::uint64_t seed;
  Trajectory trajectory;
  std::vector<NmeaSentence> nmea;
  DeviceErrors errors;
  detail::Rng gyro_noise, accel_noise, gyro_walk, accel_walk;
  FilterBank gyro_bank{false};
  FilterBank accel_bank{true};
  std::array<Vector3d, 8> gyro_out{};
  std::array<Vector3d, 8> accel_out{};
  Vector3d gyro_rw = Vector3d::Zero();
  Vector3d accel_rw = Vector3d::Zero();
  std::int64_t next_k = 0;  // next internal sample to process
  double now_s = 0.0;
  bool started = false;
  MpuConfig cfg;
  MpuOutput latched;
  std::uint64_t ticks = 0;
  // AK8963 state
  MagConfig mag_cfg;
  MagConfig last_passed{0xFF, 0xFF};  // never equal to a real first config
  std::uint8_t cntl1_now = 0;
  std::int64_t mode_start_us = 0;
  std::int64_t done_in_mode = 0;
  std::uint64_t serial = 0;  // measurements completed since power-on
  std::uint64_t unread = 0;
  MagOutput mag_last;

  Impl(const Scenario& s, std::uint64_t sd)
      : scenario(s), seed(sd), trajectory(s), nmea(generate_nmea(s, trajectory, sd)),
        errors(s.errors), gyro_noise(sd, detail::Stream::gyro), accel_noise(sd, detail::Stream::accel),
        gyro_walk(sd, detail::Stream::gyro_walk), accel_walk(sd, detail::Stream::accel_walk) {
    cfg = MpuConfig{0, 0, 0, 0, 0};  // register reset values (register map: all 0x00)
    mag_cfg.cntl1 = 0;  // AK8963 powers up in power-down mode
    mag_last.bitm = false;
  }

  [[nodiscard]] double temperature(double t) const {
    return errors.temp_start_degC +
           errors.temp_warmup_delta_degC * (1.0 - std::exp(-t / errors.temp_warmup_tau_s));
  }
  [[nodiscard]] Vector3d gyro_bias(double t) const {
    return errors.gyro.bias_rads + gyro_rw +
           errors.gyro.bias_tempco_dps_per_degC * kDeg * (temperature(t) - errors.temp_start_degC);
  }
  [[nodiscard]] Vector3d accel_offset(double t) const {
    return errors.accel.offset_mps2 + accel_rw +
           errors.accel.offset_tempco_mps2_per_degC * (temperature(t) - errors.temp_start_degC);
  }

  void step(std::int64_t k) {
    const double t = static_cast<double>(k) * kDt;
    const TruthState truth = trajectory.at(t);
    if (k > 0) {
      const double sq = std::sqrt(kDt);
      for (Eigen::Index i = 0; i < 3; ++i) {
        gyro_rw(i) += errors.gyro.bias_random_walk_dps_rts * kDeg * sq * gyro_walk.normal();
        accel_rw(i) += errors.accel.offset_random_walk_mps2_rts * sq * accel_walk.normal();
      }
    }
    // White noise per internal sample: one-sided density N -> sigma = N sqrt(fs / 2).
    const double half_fs = std::sqrt(0.5 * internal_rate_hz);
    const double sg = errors.gyro.noise_density_dps_rthz * kDeg * half_fs;
    const double sa = errors.accel.noise_density_g_rthz * bbx::imu::standard_gravity_mps2 * half_fs;
    Vector3d w = errors.gyro.scale_misalignment * truth.gyro_in_mpu_rads + gyro_bias(t);
    Vector3d f = errors.accel.scale_misalignment * truth.accel_in_mpu_mps2 + accel_offset(t);
    for (Eigen::Index i = 0; i < 3; ++i) {
      w(i) += sg * gyro_noise.normal();
      f(i) += sa * accel_noise.normal();
      const auto axis = static_cast<std::size_t>(i);
      // Self-test actuation (thesis 2.8 response at FS 0, converted with the FS 0 scale).
      if (cfg.gyro_self_test(static_cast<int>(i))) {
        w(i) += self_test_otp_lsb(errors.factory_codes.gyro[axis], 0) /
                *bbx::imu::gyro_lsb_per_dps(0) * kDeg * errors.gyro.self_test_gain(i);
      }
      if (cfg.accel_self_test(static_cast<int>(i))) {
        f(i) += self_test_otp_lsb(errors.factory_codes.accel[axis], 0) /
                *bbx::imu::accel_lsb_per_g(0) * bbx::imu::standard_gravity_mps2 *
                errors.accel.self_test_gain(i);
      }
    }
    // ADC range of the current FS (clipping happens before the digital filter).
    const double w_max = 32768.0 / (*bbx::imu::gyro_lsb_per_dps(cfg.gyro_fs_code()) / kDeg);
    const double f_max = 32768.0 / (*bbx::imu::accel_lsb_per_g(cfg.accel_fs_code()) /
                                    bbx::imu::standard_gravity_mps2);
    w = w.cwiseMax(-w_max).cwiseMin(w_max);
    f = f.cwiseMax(-f_max).cwiseMin(f_max);
    if (!started) {
      gyro_bank.reset(w);
      accel_bank.reset(f);
      started = true;
    }
    gyro_out = gyro_bank.step(w);
    accel_out = accel_bank.step(f);
    if (k % cfg.tick_divider() == 0) latch(k, t);
  }

  void latch(std::int64_t k, double t) {
    const int gcode = (cfg.gyro_config & 0x03) != 0 ? 7 : cfg.dlpf_code();
    const int acode = (cfg.accel_config2 & 0x08) != 0 ? 7 : cfg.accel_dlpf_code();
    const double g_lsb = *bbx::imu::gyro_lsb_per_dps(cfg.gyro_fs_code()) / kDeg;  // per rad/s
    const double a_lsb = *bbx::imu::accel_lsb_per_g(cfg.accel_fs_code()) /
                         bbx::imu::standard_gravity_mps2;  // per m/s^2
    MpuOutput o;
    o.tick = ticks++;
    o.t_s = t;
    (void)k;
    for (std::size_t i = 0; i < 3; ++i) {
      const auto e = static_cast<Eigen::Index>(i);
      o.gyro_raw[i] = to_int16(gyro_out[static_cast<std::size_t>(gcode)](e) * g_lsb);
      o.accel_raw[i] = to_int16(accel_out[static_cast<std::size_t>(acode)](e) * a_lsb);
    }
    o.temp_raw = to_int16((temperature(t) - temp_offset_degC) * temp_lsb_per_degC);
    latched = o;
  }

  // ---- AK8963 ----
  [[nodiscard]] std::int64_t now_us() const { return std::llround(now_s * 1e6); }

  void set_mag(const MagConfig& c) {
    // A CNTL1 write (re)starts the measurement timing; single/self-test measure once more.
    cntl1_now = c.cntl1;
    mode_start_us = now_us();
    done_in_mode = 0;
    mag_cfg = c;
    last_passed = c;
  }

  void update_mag() {
    const int mode = cntl1_now & 0x0F;
    const std::int64_t elapsed = now_us() - mode_start_us;
    std::int64_t due = 0;
    std::int64_t period = 0;
    if (mode == static_cast<int>(MagMode::continuous_2)) {
      period = std::llround(mag_continuous_2_period_s * 1e6);
      due = elapsed / period;
    } else if (mode == static_cast<int>(MagMode::continuous_1)) {
      period = std::llround(mag_continuous_1_period_s * 1e6);
      due = elapsed / period;
    } else if (mode == static_cast<int>(MagMode::single) ||
               mode == static_cast<int>(MagMode::self_test)) {
      period = std::llround(mag_conversion_s * 1e6);
      due = elapsed >= period ? 1 : 0;
    } else {
      return;
    }
    if (due <= done_in_mode) return;
    const std::int64_t fresh = due - done_in_mode;
    serial += static_cast<std::uint64_t>(fresh);
    unread += static_cast<std::uint64_t>(fresh);
    done_in_mode = due;
    const double t_m = static_cast<double>(mode_start_us + due * period) * 1e-6;
    measure(t_m, mode == static_cast<int>(MagMode::self_test));
    if (mode == static_cast<int>(MagMode::single) || mode == static_cast<int>(MagMode::self_test)) {
      cntl1_now = static_cast<std::uint8_t>(cntl1_now & 0x10);  // back to power-down (8.3.6)
    }
  }

  void measure(double t_m, bool self_test) {
    const int bits = (cntl1_now & 0x10) != 0 ? 16 : 14;
    const double res = *bbx::imu::mag_uT_per_lsb(bits);
    const int max_counts = *bbx::imu::mag_max_abs_counts(bits);
    Vector3d h;
    if (self_test && mag_cfg.self_field()) {
      // Internal source, uT (ambient excluded; consistent with the thesis printout hx=+3, hy=-1).
      h = errors.mag.self_test_field_lsb16 * *bbx::imu::mag_uT_per_lsb(16);
    } else {
      // thesis 2.20: y = W (R B) + V, with W = soft_iron and V = hard_iron_uT.
      h = errors.mag.soft_iron * trajectory.at(t_m).mag_in_mag_uT + errors.mag.hard_iron_uT;
    }
    for (Eigen::Index i = 0; i < 3; ++i) {
      h(i) += errors.mag.noise_uT *
              detail::normal_at(seed, detail::Stream::mag, serial * 3 + static_cast<std::uint64_t>(i));
    }
    MagOutput o;
    // Datasheet 6.4.3.6: overflow when |X| + |Y| + |Z| >= 4912 uT; the data is then not valid.
    o.hofl = h.cwiseAbs().sum() >= 4912.0;
    for (std::size_t i = 0; i < 3; ++i) {
      const double counts =
          h(static_cast<Eigen::Index>(i)) / (res * bbx::imu::mag_asa_factor(errors.mag.asa[i]));
      const double r = std::clamp(std::nearbyint(counts), -static_cast<double>(max_counts),
                                  static_cast<double>(max_counts));
      o.h_raw[i] = static_cast<std::int16_t>(r);
    }
    o.bitm = bits == 16;
    o.measurement = serial;
    o.t_measured_s = t_m;
    mag_last = o;
  }
};

DeviceModel::DeviceModel(const Scenario& scenario, std::uint64_t seed)
    : impl_(std::make_unique<Impl>(scenario, seed)) {}  // internal sample 0 runs at advance_to(0)
DeviceModel::~DeviceModel() = default;
DeviceModel::DeviceModel(DeviceModel&&) noexcept = default;
DeviceModel& DeviceModel::operator=(DeviceModel&&) noexcept = default;

void DeviceModel::advance_to(double t_s) {
  Impl& m = *impl_;
  if (t_s < m.now_s || t_s < 0.0) {
    throw std::invalid_argument("DeviceModel::advance_to: time went backwards (or negative)");
  }
  while (static_cast<double>(m.next_k) * kDt <= t_s + 1e-9) {
    m.step(m.next_k);
    ++m.next_k;
  }
  m.now_s = t_s;
  m.update_mag();
}

double DeviceModel::time_s() const { return impl_->now_s; }
double DeviceModel::duration_s() const { return impl_->trajectory.duration_s(); }

void DeviceModel::set_mpu_config(const MpuConfig& config) { impl_->cfg = config; }

MpuOutput DeviceModel::mpu_sample(const MpuConfig& config) {
  set_mpu_config(config);
  return impl_->latched;
}

double DeviceModel::next_mpu_tick_s(const MpuConfig& config) const {
  const auto div = static_cast<std::int64_t>(config.tick_divider());
  const auto k_now = static_cast<std::int64_t>(std::floor(impl_->now_s * internal_rate_hz + 1e-9));
  return static_cast<double>((k_now / div + 1) * div) * kDt;
}

void DeviceModel::set_mag_config(const MagConfig& config) {
  impl_->update_mag();
  impl_->set_mag(config);
}

void DeviceModel::preset_mag_config(const MagConfig& config) {
  set_mag_config(config);
  const int mode = config.mode();
  double period = 0.0;
  if (mode == static_cast<int>(MagMode::continuous_2)) period = mag_continuous_2_period_s;
  if (mode == static_cast<int>(MagMode::continuous_1)) period = mag_continuous_1_period_s;
  impl_->mode_start_us -= std::llround(period * 1e6);
  impl_->update_mag();
}

MagOutput DeviceModel::mag_sample(const MagConfig& config) {
  if (!(config == impl_->last_passed)) set_mag_config(config);
  impl_->update_mag();
  MagOutput o = impl_->mag_last;
  o.drdy = impl_->unread >= 1;
  const int mode = impl_->cntl1_now & 0x0F;
  o.dor = impl_->unread >= 2 && (mode == 2 || mode == 6);
  o.cntl1_now = impl_->cntl1_now;
  return o;
}

void DeviceModel::mag_data_read() { impl_->unread = 0; }

const MpuFactoryCodes& DeviceModel::factory_codes() const { return impl_->errors.factory_codes; }
std::array<std::uint8_t, 3> DeviceModel::asa() const { return impl_->errors.mag.asa; }
TruthState DeviceModel::truth() const { return impl_->trajectory.at(impl_->now_s); }
const Trajectory& DeviceModel::trajectory() const { return impl_->trajectory; }
const std::vector<NmeaSentence>& DeviceModel::nmea() const { return impl_->nmea; }
const std::vector<ScenarioEvent>& DeviceModel::events() const { return impl_->scenario.events; }
const DeviceErrors& DeviceModel::errors() const { return impl_->errors; }
Eigen::Vector3d DeviceModel::gyro_bias_now_rads() const { return impl_->gyro_bias(impl_->now_s); }
Eigen::Vector3d DeviceModel::accel_offset_now_mps2() const { return impl_->accel_offset(impl_->now_s); }
double DeviceModel::temperature_degC() const { return impl_->temperature(impl_->now_s); }

}  // namespace bbx::sim
