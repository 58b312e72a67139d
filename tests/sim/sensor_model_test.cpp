// MPU-9250 / AK8963 model against datasheet facts (acceptance 2): noise density, quantisation,
// int16 saturation, ASA correction, AK8963 axis mapping, HOFL, DRDY/DOR, self-test responses.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <complex>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>
#include <bbx/sim/scenario_builders.hpp>
#include <bbx/sim/offline_run.hpp>
#include <bbx/sim/device_model.hpp>

#include "test_support.hpp"

namespace bbx::sim {
namespace {

using test::kDeg;
constexpr double kG0 = 9.80665;

Scenario level_static(double duration_s) {
  Scenario s;
  s.name = "level_static";
  s.gps.enabled = false;
  PoseSegment p;
  p.duration_s = duration_s;
  p.transition_s = 0.0;
  s.segments.emplace_back(p);
  s.errors = DeviceErrors::ideal();
  return s;
}

/// One-sided PSD averaged over [f_lo, f_hi] by Welch (Hann, 1024 points, 50 % overlap).
double mean_psd(const std::vector<double>& x, double fs, double f_lo, double f_hi) {
  const std::size_t n = 1024;
  std::vector<double> win(n);
  double wss = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    win[i] = 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * static_cast<double>(i) / n));
    wss += win[i] * win[i];
  }
  const auto k_lo = static_cast<std::size_t>(std::ceil(f_lo * n / fs));
  const auto k_hi = static_cast<std::size_t>(std::floor(f_hi * n / fs));
  double sum = 0.0;
  int count = 0;
  for (std::size_t start = 0; start + n <= x.size(); start += n / 2) {
    double mean = 0.0;
    for (std::size_t i = 0; i < n; ++i) mean += x[start + i];
    mean /= n;
    for (std::size_t k = k_lo; k <= k_hi; ++k) {
      std::complex<double> acc = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        acc += (x[start + i] - mean) * win[i] *
               std::polar(1.0, -2.0 * std::numbers::pi * static_cast<double>(k * i) / n);
      }
      sum += 2.0 * std::norm(acc) / (fs * wss);
      ++count;
    }
  }
  return sum / count;
}

TEST(SensorModel, NoiseDensityWithin10PercentOfDatasheet) {
  Scenario s = level_static(40.0);
  s.errors.gyro.noise_density_dps_rthz = 0.01;   // product spec. Table 1
  s.errors.accel.noise_density_g_rthz = 300e-6;  // product spec. Table 2
  s.sensor = SensorConfig{0, 0, 2, 2, 0, 16, 6};  // +-2 g, +-250 dps, DLPF 92/99 Hz, 1 kHz output
  const SimResult r = simulate(s, 11);
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> gx, ax;
    for (const auto& smp : r.samples) {
      gx.push_back(smp.gyro_rads(axis) / kDeg);
      ax.push_back(smp.accel_mps2(axis) / kG0);
    }
    const double g_asd = std::sqrt(mean_psd(gx, 1000.0, 1.0, 9.0));
    const double a_asd = std::sqrt(mean_psd(ax, 1000.0, 1.0, 9.0));
    std::printf("[ noise ] axis %d: gyro %.5f dps/rtHz (datasheet 0.01), accel %.1f ug/rtHz (300)\n",
                axis, g_asd, a_asd * 1e6);
    EXPECT_NEAR(g_asd, 0.01, 0.001);
    EXPECT_NEAR(a_asd, 300e-6, 30e-6);
  }
}

TEST(SensorModel, QuantisationIsExactForEveryFullScale) {
  // Gravity of the Earth model along MPU z (z up) and -123.4 dps about MPU z (body z = -MPU z).
  for (int fs = 0; fs < 4; ++fs) {
    Scenario s;
    s.gps.enabled = false;
    s.errors = DeviceErrors::ideal();
    s.sensor.accel_fs_code = fs;
    s.sensor.gyro_fs_code = fs;
    RotationSegment rot;
    rot.duration_s = 3.0;
    rot.rate_dps = 123.4;
    rot.ramp_s = 0.5;
    s.segments.emplace_back(rot);
    const SimResult r = simulate(s, 1);
    const auto& mid = r.samples[150];  // t = 1.5 s, inside the constant-rate part, DLPF settled
    const double a_counts = 9.7808439 / kG0 * 16384.0 / (1 << fs);
    const double g_lsb[] = {131.0, 65.5, 32.8, 16.4};
    const double g_counts = -123.4 * g_lsb[fs];
    EXPECT_EQ(mid.accel_raw.xyz[2], static_cast<int>(std::lround(a_counts))) << "fs " << fs;
    EXPECT_EQ(mid.accel_raw.xyz[0], 0);
    EXPECT_EQ(mid.accel_raw.xyz[1], 0);
    EXPECT_EQ(mid.gyro_raw.xyz[2], static_cast<int>(std::lround(g_counts))) << "fs " << fs;
    EXPECT_EQ(mid.gyro_raw.xyz[0], 0);
    // SI in the sample is the datasheet conversion of the counts.
    EXPECT_DOUBLE_EQ(mid.accel_mps2.z(), std::round(a_counts) / (16384.0 / (1 << fs)) * kG0);
  }
}

TEST(SensorModel, Int16SaturationIsExact) {
  // Gyro: 300 dps at +-250 dps full scale, both signs (MPU z = -body z).
  for (double sign : {1.0, -1.0}) {
    Scenario s;
    s.gps.enabled = false;
    s.errors = DeviceErrors::ideal();
    s.sensor.gyro_fs_code = 0;
    RotationSegment rot;
    rot.duration_s = 2.0;
    rot.rate_dps = 300.0;
    rot.axis_body = Eigen::Vector3d(0.0, 0.0, sign);
    s.segments.emplace_back(rot);
    const SimResult r = simulate(s, 1);
    const auto& mid = r.samples[100];
    EXPECT_EQ(mid.gyro_raw.xyz[2], sign > 0 ? -32768 : 32767);
    EXPECT_TRUE(mid.flags & bbx::imu::flag_gyro_saturated);
  }
  // Accel: 20 g frontal and rear pulses at +-16 g full scale (MPU x = -body x).
  for (const char* dir : {"frontal", "rear"}) {
    Scenario s;
    s.gps.enabled = false;
    s.errors = DeviceErrors::ideal();
    s.sensor.accel_fs_code = 3;
    s.sensor.accel_dlpf_code = 1;
    DriveSegment d;
    d.duration_s = 10.0;
    d.speed_end_kmh = 80.0;
    s.segments.emplace_back(d);
    CrashSegment c;
    c.duration_s = 0.1;
    c.peak_g = 20.0;
    c.pdof_deg = std::string(dir) == "frontal" ? 0.0 : 180.0;
    c.stop_s = 1.0;
    s.segments.emplace_back(c);
    const SimResult r = simulate(s, 1);
    int mx = 0, mn = 0;
    for (const auto& smp : r.samples) {
      mx = std::max<int>(mx, smp.accel_raw.xyz[0]);
      mn = std::min<int>(mn, smp.accel_raw.xyz[0]);
    }
    if (std::string(dir) == "frontal") EXPECT_EQ(mx, 32767); else EXPECT_EQ(mn, -32768);
  }
}

TEST(SensorModel, AsaCorrectionIsExact) {
  Scenario s = level_static(2.0);
  s.errors.mag.asa = {179, 180, 167};
  const SimResult r = simulate(s, 1);
  const TruthState& t = r.truth[50];
  const auto& smp = r.samples[50];
  ASSERT_FALSE(smp.flags & bbx::imu::flag_mag_not_ready);
  for (int i = 0; i < 3; ++i) {
    const double asa = s.errors.mag.asa[static_cast<std::size_t>(i)];
    const double factor = (asa - 128.0) * 0.5 / 128.0 + 1.0;  // thesis 2.9, typed independently
    EXPECT_EQ(smp.mag_raw.xyz[static_cast<std::size_t>(i)],
              static_cast<int>(std::lround(t.mag_in_mag_uT(i) / (0.15 * factor))));
    EXPECT_NEAR(smp.mag_uT(i), t.mag_in_mag_uT(i), 0.5 * 0.15 * factor + 1e-12);
  }
}

TEST(SensorModel, Ak8963AxisMappingAsDocumented) {
  // Thesis zero orientation: MPU -x north, +y east, -z down (body level, heading 0).
  Scenario s = level_static(2.0);
  const SimResult r = simulate(s, 1);
  const double inc = s.earth.inclination_deg * kDeg, dec = s.earth.declination_deg * kDeg;
  const double mn = s.earth.field_total_uT * std::cos(inc) * std::cos(dec);
  const double me = s.earth.field_total_uT * std::cos(inc) * std::sin(dec);
  const double md = s.earth.field_total_uT * std::sin(inc);
  // field in MPU frame = (-mn, me, -md); x_mag = y_mpu, y_mag = x_mpu, z_mag = -z_mpu.
  const auto& smp = r.samples[100];
  EXPECT_NEAR(smp.mag_uT.x(), me, 0.08);
  EXPECT_NEAR(smp.mag_uT.y(), -mn, 0.08);
  EXPECT_NEAR(smp.mag_uT.z(), md, 0.08);
  EXPECT_NEAR(smp.accel_mps2.z(), 9.7808439, 0.0006);  // MPU z up reads +1 g
}

TEST(SensorModel, HoflSetBeyondMeasurementRangeAnd14BitScale) {
  Scenario s = level_static(1.0);
  s.errors.mag.hard_iron_uT = Eigen::Vector3d(5000.0, 100.0, 0.0);
  SimResult r = simulate(s, 1);
  const auto& smp = r.samples[50];
  EXPECT_EQ(smp.mag_raw.xyz[0], 32760);  // clamped to the datasheet's data range
  EXPECT_TRUE(r.registers[50].mag.st2() & 0x08);
  EXPECT_TRUE(smp.flags & bbx::imu::flag_mag_overflow);

  Scenario s14 = level_static(1.0);
  s14.sensor.mag_output_bits = 14;
  r = simulate(s14, 1);
  EXPECT_FALSE(r.registers[50].mag.st2() & 0x10);  // BITM = 0 in 14-bit mode
  EXPECT_FALSE(r.registers[50].mag.st2() & 0x08);
  EXPECT_EQ(r.samples[50].mag_raw.xyz[2], static_cast<int>(std::lround(r.truth[50].mag_in_mag_uT.z() / 0.6)));
}

TEST(SensorModel, DrdyDorAndSingleMeasurementTiming) {
  Scenario s = level_static(2.0);
  DeviceModel sim(s, 1);
  const MagConfig cont{0x16, 0x00};
  sim.set_mag_config(cont);
  sim.advance_to(0.005);
  EXPECT_FALSE(sim.mag_sample(cont).drdy);
  sim.advance_to(0.010);
  MagOutput o = sim.mag_sample(cont);
  EXPECT_TRUE(o.drdy);
  EXPECT_FALSE(o.dor);
  EXPECT_EQ(o.st1(), 0x01);
  sim.advance_to(0.035);  // two more measurements unread -> overrun
  o = sim.mag_sample(cont);
  EXPECT_TRUE(o.dor);
  sim.mag_data_read();
  o = sim.mag_sample(cont);
  EXPECT_FALSE(o.drdy);
  EXPECT_FALSE(o.dor);
  const MagConfig single{0x11, 0x00};
  sim.set_mag_config(single);
  sim.advance_to(0.035 + 0.007);
  EXPECT_FALSE(sim.mag_sample(single).drdy);
  sim.advance_to(0.035 + 0.0073);
  o = sim.mag_sample(single);
  EXPECT_TRUE(o.drdy);
  EXPECT_EQ(o.cntl1_now, 0x10);  // back to power-down, 16-bit kept
  sim.mag_data_read();
  sim.advance_to(0.2);
  EXPECT_FALSE(sim.mag_sample(single).drdy);  // no further measurements
}

/// Thesis 2.1.4 procedure on the online model: 200-sample means with self-test off and on.
Eigen::Vector3d self_test_ratio(const DeviceErrors& errors, bool gyro) {
  Scenario s = level_static(3.0);
  s.errors = errors;
  DeviceModel sim(s, 3);
  MpuConfig cfg = MpuConfig::from_codes(0, 0, 2, 2, 0);  // 2 g, 250 dps, DLPF 2, 1 kHz
  auto mean = [&](double t0) {
    Eigen::Vector3d acc = Eigen::Vector3d::Zero();
    for (int k = 0; k < 200; ++k) {
      sim.advance_to(t0 + k * 1e-3);
      const MpuOutput o = sim.mpu_sample(cfg);
      for (int i = 0; i < 3; ++i) {
        acc(i) += gyro ? o.gyro_raw[static_cast<std::size_t>(i)] : o.accel_raw[static_cast<std::size_t>(i)];
      }
    }
    return Eigen::Vector3d(acc / 200.0);
  };
  sim.advance_to(0.25);
  sim.set_mpu_config(cfg);
  const Eigen::Vector3d off = mean(0.25);
  cfg.gyro_config |= 0xE0;
  cfg.accel_config |= 0xE0;
  sim.set_mpu_config(cfg);
  const Eigen::Vector3d on = mean(0.25 + 0.2 + 0.05);
  Eigen::Vector3d ratio;
  for (int i = 0; i < 3; ++i) {
    const std::uint8_t code = gyro ? errors.factory_codes.gyro[static_cast<std::size_t>(i)]
                                   : errors.factory_codes.accel[static_cast<std::size_t>(i)];
    const double otp = 2620.0 * std::pow(1.01, code - 1.0);  // thesis 2.8 at FS = 0
    ratio(i) = (on(i) - off(i)) / otp;
  }
  return ratio;
}

TEST(SensorModel, SelfTestResponseMatchesFactoryValue) {
  const DeviceErrors healthy;  // defaults, with bias and noise
  const Eigen::Vector3d g = self_test_ratio(healthy, true);
  const Eigen::Vector3d a = self_test_ratio(healthy, false);
  std::printf("[ selftest ] gyro ratio %.4f %.4f %.4f, accel ratio %.4f %.4f %.4f\n", g.x(), g.y(),
              g.z(), a.x(), a.y(), a.z());
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(g(i), 1.0, 0.02);
    EXPECT_NEAR(a(i), 1.0, 0.02);
  }
  DeviceErrors failing;
  failing.gyro.self_test_gain = Eigen::Vector3d(1.0, 0.3, 1.0);
  failing.accel.self_test_gain = Eigen::Vector3d(1.0, 1.0, 1.8);
  EXPECT_LT(self_test_ratio(failing, true).y(), 0.5);    // fails thesis Table 2.1
  EXPECT_GT(self_test_ratio(failing, false).z(), 1.5);
}

TEST(SensorModel, Ak8963SelfTestFieldHealthyAndFailing) {
  auto run = [](const Eigen::Vector3d& field) {
    Scenario s = level_static(1.0);
    s.errors = DeviceErrors{};
    s.errors.mag.self_test_field_lsb16 = field;
    DeviceModel sim(s, 4);
    const MagConfig st{0x18, 0x40};  // 16-bit self-test mode, ASTC SELF
    sim.set_mag_config(st);
    sim.advance_to(0.010);
    const MagOutput o = sim.mag_sample(st);
    EXPECT_TRUE(o.drdy);
    Eigen::Vector3d adj;
    for (std::size_t i = 0; i < 3; ++i) {
      adj(static_cast<Eigen::Index>(i)) = o.h_raw[i] * bbx::imu::mag_asa_factor(s.errors.mag.asa[i]);
    }
    return adj;
  };
  const Eigen::Vector3d healthy = run(DeviceErrors{}.mag.self_test_field_lsb16);
  EXPECT_TRUE(std::abs(healthy.x()) <= 200 && std::abs(healthy.y()) <= 200 &&
              healthy.z() >= -3200 && healthy.z() <= -800);  // thesis Table 2.2 / datasheet
  EXPECT_NEAR(healthy.z(), -1350.0, 10.0);
  const Eigen::Vector3d failing = run(Eigen::Vector3d(3.0, -1.0, -743.0));  // the thesis printout
  EXPECT_GT(failing.z(), -800.0);
}

TEST(SensorModel, RuntimeFullScaleChangeAndRegisterBytes) {
  Scenario s = level_static(2.0);
  DeviceModel sim(s, 1);
  MpuConfig cfg = MpuConfig::from_codes(0, 0, 3, 3, 9);
  sim.set_mpu_config(cfg);
  sim.advance_to(0.5);
  EXPECT_EQ(sim.mpu_sample(cfg).accel_raw[2], 16341);  // 9.7808439 / 9.80665 * 16384
  cfg.accel_config = 0x10;  // 8 g
  sim.set_mpu_config(cfg);
  sim.advance_to(0.52);
  const MpuOutput o = sim.mpu_sample(cfg);
  EXPECT_EQ(o.accel_raw[2], 4085);
  const auto bytes = o.registers();
  EXPECT_EQ(bytes[4], 0x0F);  // 4085 = 0x0FF5, big-endian
  EXPECT_EQ(bytes[5], 0xF5);
  EXPECT_EQ(o.temp_raw, static_cast<int>(std::lround((25.0 - 21.0) * 333.87)));
  EXPECT_NEAR(sim.next_mpu_tick_s(cfg), 0.53, 1e-12);
  EXPECT_DOUBLE_EQ(self_test_otp_lsb(1, 0), 2620.0);
  EXPECT_DOUBLE_EQ(self_test_otp_lsb(1, 2), 655.0);
}

TEST(SensorModel, StaticGyroMeanIsTheTrueBias) {
  const SimResult r = simulate(test::bundled("static_gyro_1000"), 3);
  ASSERT_EQ(r.samples.size(), 1000u);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& smp : r.samples) mean += smp.gyro_rads;
  mean /= 1000.0;
  const Eigen::Vector3d bias = r.gyro_bias_rads[500];
  // thesis 4.1 in counts at 250 dps: 66.583, 66.710, 44.185.
  const Eigen::Vector3d counts = mean / kDeg * 131.0;
  std::printf("[ bias ] static gyro mean %.2f %.2f %.2f counts (thesis 66.58 66.71 44.19)\n",
              counts.x(), counts.y(), counts.z());
  EXPECT_LT((mean - bias).norm() / kDeg, 0.01);
}

}  // namespace
}  // namespace bbx::sim

namespace bbx::sim {
namespace {

TEST(SensorModel, FirstOfflineSampleUsesTheConfiguredScaleAndHasMagData) {
  Scenario s;
  s.gps.enabled = false;
  s.errors = DeviceErrors::ideal();
  PoseSegment p;
  p.duration_s = 1.0;
  s.segments.emplace_back(p);
  const SimResult r = simulate(s, 1);  // default 8 g: 4096 LSB/g
  EXPECT_EQ(r.samples[0].accel_raw.xyz[2], r.samples[10].accel_raw.xyz[2]);
  EXPECT_EQ(r.samples[0].accel_raw.xyz[2], static_cast<int>(std::lround(9.7808439 / 9.80665 * 4096.0)));
  EXPECT_EQ(r.samples[0].flags, 0u);  // AK8963 configured before acquisition: data ready
}

}  // namespace
}  // namespace bbx::sim
