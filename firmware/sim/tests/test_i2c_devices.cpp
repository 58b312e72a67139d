// SPDX-License-Identifier: GPL-3.0-or-later
// Datasheet behaviour of the virtual I2C chips, driven through the bus as the TWI master would.
#include <bbx/rig/ak8963.hpp>
#include <bbx/rig/eeprom_24aa1025.hpp>
#include <bbx/rig/i2c_bus.hpp>
#include <bbx/rig/mpu9250.hpp>

#include <gtest/gtest.h>

#include <vector>

namespace bbx::rig {
namespace {

// Signal table: the reading encodes the time and configuration it was asked for, so each test
// knows the exact register bytes to expect.
class TableSignals final : public SensorSignals {
 public:
  MpuReading mpu_sample(double t_s, const MpuConfig& cfg) override {
    last_mpu_cfg = cfg;
    ++mpu_calls;
    MpuReading r;
    const auto ms = static_cast<std::int16_t>(t_s * 1000.0 + 0.5);
    r.accel_raw = {ms, static_cast<std::int16_t>(-ms), static_cast<std::int16_t>(cfg.accel_fs_code)};
    r.temp_raw = 0x1234;
    r.gyro_raw = {static_cast<std::int16_t>(cfg.gyro_fs_code), static_cast<std::int16_t>(cfg.gyro_self_test_xyz),
                  static_cast<std::int16_t>(-32768)};
    return r;
  }
  MagReading mag_sample(double t_s, const MagConfig& cfg) override {
    ++mag_calls;
    MagReading r;
    r.h_raw = {static_cast<std::int16_t>(t_s * 1000.0 + 0.5), static_cast<std::int16_t>(cfg.self_test ? -1000 : 200),
               static_cast<std::int16_t>(cfg.bits16 ? 16 : 14)};
    r.overflow = overflow_next;
    return r;
  }
  [[nodiscard]] std::array<std::uint8_t, 6> mpu_self_test_codes() const override {
    return {0xA1, 0xA2, 0xA3, 0x61, 0x62, 0x63};
  }
  [[nodiscard]] std::array<std::uint8_t, 3> mag_asa() const override { return {179, 180, 167}; }
  MpuConfig last_mpu_cfg;
  int mpu_calls = 0, mag_calls = 0;
  bool overflow_next = false;
};

struct Bus {
  TableSignals sig;
  Mpu9250 mpu{sig};
  Ak8963 ak{sig, mpu};
  Eeprom24aa1025 ee0{0};
  Eeprom24aa1025 ee1{1};
  I2cBus bus;
  Bus() {
    bus.attach(mpu);
    bus.attach(ak);
    bus.attach(ee0);
    bus.attach(ee1);
  }
  void advance(double t) {
    mpu.advance_to(t);
    ak.advance_to(t);
  }
  bool write_regs(std::uint8_t addr7, std::vector<std::uint8_t> bytes, double t) {
    advance(t);
    if (!bus.start(static_cast<std::uint8_t>(addr7 << 1), t)) { bus.stop(t); return false; }
    for (auto b : bytes) if (!bus.write(b, t)) { bus.stop(t); return false; }
    bus.stop(t);
    return true;
  }
  // Register read with repeated START, as Wire's requestFrom after endTransmission(false) does.
  std::vector<std::uint8_t> read_regs(std::uint8_t addr7, std::uint8_t reg, int n, double t) {
    advance(t);
    std::vector<std::uint8_t> out;
    if (!bus.start(static_cast<std::uint8_t>(addr7 << 1), t) || !bus.write(reg, t)) { bus.stop(t); return out; }
    if (!bus.start(static_cast<std::uint8_t>((addr7 << 1) | 1), t)) { bus.stop(t); return out; }
    for (int i = 0; i < n; ++i) out.push_back(bus.read(t));
    bus.stop(t);
    return out;
  }
};

TEST(Mpu9250, ResetValuesWhoAmIAndSelfTestCodes) {
  Bus b;
  EXPECT_EQ(b.read_regs(0x68, 0x75, 1, 0.0), std::vector<std::uint8_t>{0x71});
  EXPECT_EQ(b.read_regs(0x68, 0x6B, 1, 0.0), std::vector<std::uint8_t>{0x01});  // PWR_MGMT_1 reset
  EXPECT_EQ(b.read_regs(0x68, 0x00, 3, 0.0), (std::vector<std::uint8_t>{0xA1, 0xA2, 0xA3}));
  EXPECT_EQ(b.read_regs(0x68, 0x0D, 3, 0.0), (std::vector<std::uint8_t>{0x61, 0x62, 0x63}));
  // WHO_AM_I is read-only.
  EXPECT_TRUE(b.write_regs(0x68, {0x75, 0x00}, 0.0));
  EXPECT_EQ(b.read_regs(0x68, 0x75, 1, 0.0), std::vector<std::uint8_t>{0x71});
}

TEST(Mpu9250, SampleRateFromSmplrtDivAndDlpf) {
  Bus b;
  struct Row { std::uint8_t div, config, gyro_config; double rate_hz; };
  const Row rows[] = {{9, 3, 0x18, 100.0}, {0, 2, 0x00, 1000.0}, {4, 6, 0x00, 200.0},
                      {9, 0, 0x00, 8000.0}, {9, 7, 0x00, 8000.0}, {9, 3, 0x01, 32000.0}};
  for (const Row& r : rows) {
    ASSERT_TRUE(b.write_regs(0x68, {0x19, r.div, r.config, r.gyro_config}, 0.0));
    EXPECT_DOUBLE_EQ(b.mpu.sample_rate_hz(), r.rate_hz) << int(r.div) << " " << int(r.config);
  }
}

TEST(Mpu9250, LatchedDataReadyInterruptAndBurstRead) {
  Bus b;
  // Operation configuration of HARDWARE.md: 100 Hz, DLPF 3, +-8 g, +-2000 dps, INT latched.
  ASSERT_TRUE(b.write_regs(0x68, {0x19, 9, 3, 0x18, 0x10}, 0.0));
  ASSERT_TRUE(b.write_regs(0x68, {0x37, 0x22, 0x01}, 0.0));  // INT_PIN_CFG, INT_ENABLE
  b.advance(0.5);
  (void)b.read_regs(0x68, 0x3A, 1, 0.5);
  const double t0 = *b.mpu.next_event_s();
  EXPECT_FALSE(b.mpu.int_pin_high());
  b.advance(t0);
  EXPECT_TRUE(b.mpu.int_pin_high());
  // Still high until INT_STATUS is read (LATCH_INT_EN), even after other reads.
  (void)b.read_regs(0x68, 0x3B, 2, t0 + 1e-4);
  EXPECT_TRUE(b.mpu.int_pin_high());
  EXPECT_EQ(b.read_regs(0x68, 0x3A, 1, t0 + 2e-4), std::vector<std::uint8_t>{0x01});
  EXPECT_FALSE(b.mpu.int_pin_high());
  EXPECT_EQ(b.read_regs(0x68, 0x3A, 1, t0 + 3e-4), std::vector<std::uint8_t>{0x00});
  // Big-endian output registers latched at the tick, with the configuration passed through.
  const auto d = b.read_regs(0x68, 0x3B, 14, t0 + 4e-4);
  const auto ms = static_cast<std::uint16_t>(t0 * 1000.0 + 0.5);
  const auto neg = static_cast<std::uint16_t>(-static_cast<int>(ms));
  EXPECT_EQ(d, (std::vector<std::uint8_t>{static_cast<std::uint8_t>(ms >> 8), static_cast<std::uint8_t>(ms),
                                          static_cast<std::uint8_t>(neg >> 8), static_cast<std::uint8_t>(neg),
                                          0x00, 0x02, 0x12, 0x34, 0x00, 0x03, 0x00, 0x00, 0x80, 0x00}));
  EXPECT_DOUBLE_EQ(b.sig.last_mpu_cfg.sample_rate_hz, 100.0);
  // Next tick 10 ms later.
  EXPECT_NEAR(*b.mpu.next_event_s() - t0, 0.010, 1e-12);
}

TEST(Mpu9250, PulsedInterruptActiveLowAndSleep) {
  Bus b;
  ASSERT_TRUE(b.write_regs(0x68, {0x37, 0x80, 0x01}, 0.0));  // ACTL (active low), 50 us pulse
  EXPECT_TRUE(b.mpu.int_pin_high());
  const double t0 = *b.mpu.next_event_s();
  b.advance(t0);
  EXPECT_FALSE(b.mpu.int_pin_high());
  b.advance(t0 + 49e-6);
  EXPECT_FALSE(b.mpu.int_pin_high());
  b.advance(t0 + 51e-6);
  EXPECT_TRUE(b.mpu.int_pin_high());
  ASSERT_TRUE(b.write_regs(0x68, {0x6B, 0x40}, 0.1));  // SLEEP
  const auto samples = b.mpu.samples_latched();
  b.advance(0.2);  // the last pulse ends, then nothing
  EXPECT_FALSE(b.mpu.next_event_s().has_value());
  EXPECT_EQ(b.mpu.samples_latched(), samples);
}

TEST(Mpu9250, SelfTestBitsReachTheSignalSourceAndHResetRestores) {
  Bus b;
  ASSERT_TRUE(b.write_regs(0x68, {0x1B, 0xE0, 0xE0}, 0.0));
  b.advance(0.05);
  EXPECT_EQ(b.sig.last_mpu_cfg.gyro_self_test_xyz, 0x07);
  EXPECT_EQ(b.sig.last_mpu_cfg.accel_self_test_xyz, 0x07);
  ASSERT_TRUE(b.write_regs(0x68, {0x6B, 0x80}, 0.06));
  EXPECT_EQ(b.read_regs(0x68, 0x1B, 2, 0.06), (std::vector<std::uint8_t>{0x00, 0x00}));
  EXPECT_EQ(b.read_regs(0x68, 0x6B, 1, 0.06), std::vector<std::uint8_t>{0x01});
}

TEST(Ak8963, VisibleOnlyInBypassMode) {
  Bus b;
  EXPECT_TRUE(b.read_regs(0x0C, 0x00, 1, 0.0).empty());  // NACK: behind the MPU's I2C master
  ASSERT_TRUE(b.write_regs(0x68, {0x37, 0x02}, 0.0));
  EXPECT_EQ(b.read_regs(0x0C, 0x00, 1, 0.0), std::vector<std::uint8_t>{0x48});
  ASSERT_TRUE(b.write_regs(0x68, {0x6A, 0x20}, 0.0));  // I2C_MST_EN takes the aux bus back
  EXPECT_TRUE(b.read_regs(0x0C, 0x00, 1, 0.0).empty());
}

TEST(Ak8963, FuseRomAndContinuousMode2) {
  Bus b;
  ASSERT_TRUE(b.write_regs(0x68, {0x37, 0x02}, 0.0));
  EXPECT_EQ(b.read_regs(0x0C, 0x10, 3, 0.0), (std::vector<std::uint8_t>{0, 0, 0}));  // not in fuse mode
  ASSERT_TRUE(b.write_regs(0x0C, {0x0A, 0x1F}, 0.0));
  EXPECT_EQ(b.read_regs(0x0C, 0x10, 3, 0.0), (std::vector<std::uint8_t>{179, 180, 167}));
  ASSERT_TRUE(b.write_regs(0x0C, {0x0A, 0x00}, 0.001));
  ASSERT_TRUE(b.write_regs(0x0C, {0x0A, 0x16}, 0.002));  // 16-bit, continuous 2 (100 Hz)
  EXPECT_EQ(b.read_regs(0x0C, 0x02, 1, 0.0115), std::vector<std::uint8_t>{0x00});  // not yet
  const auto d = b.read_regs(0x0C, 0x02, 8, 0.0125);  // ST1..ST2 in one burst
  ASSERT_EQ(d.size(), 8u);
  EXPECT_EQ(d[0], 0x01);  // DRDY
  EXPECT_EQ(d[1] | (d[2] << 8), 12);  // measured at 12 ms, little-endian
  EXPECT_EQ(static_cast<std::int16_t>(d[3] | (d[4] << 8)), 200);
  EXPECT_EQ(d[5] | (d[6] << 8), 16);
  EXPECT_EQ(d[7], 0x10);  // ST2: BITM, no HOFL
  EXPECT_EQ(b.read_regs(0x0C, 0x02, 1, 0.0126), std::vector<std::uint8_t>{0x00});  // DRDY cleared
  // Skipped measurement sets DOR; overflow sets HOFL.
  b.sig.overflow_next = true;
  const auto e = b.read_regs(0x0C, 0x02, 8, 0.0425);
  EXPECT_EQ(e[0], 0x03);  // DRDY | DOR
  EXPECT_EQ(e[7], 0x18);  // BITM | HOFL
}

TEST(Ak8963, SingleAndSelfTestModesReturnToPowerDown) {
  Bus b;
  ASSERT_TRUE(b.write_regs(0x68, {0x37, 0x02}, 0.0));
  ASSERT_TRUE(b.write_regs(0x0C, {0x0C, 0x40}, 0.0));  // ASTC SELF
  ASSERT_TRUE(b.write_regs(0x0C, {0x0A, 0x18}, 0.0));  // self-test mode, 16-bit
  const auto d = b.read_regs(0x0C, 0x02, 8, 0.010);
  EXPECT_EQ(d[0], 0x01);
  EXPECT_EQ(static_cast<std::int16_t>(d[3] | (d[4] << 8)), -1000);  // self-test field applied
  EXPECT_EQ(b.read_regs(0x0C, 0x0A, 1, 0.010), std::vector<std::uint8_t>{0x10});  // power-down
  EXPECT_FALSE(b.ak.next_event_s().has_value());
}

TEST(Ak8963, DataProtectedUntilSt2IsRead) {
  Bus b;
  ASSERT_TRUE(b.write_regs(0x68, {0x37, 0x02}, 0.0));
  ASSERT_TRUE(b.write_regs(0x0C, {0x0A, 0x16}, 0.0));  // measurements at 10, 20, 30 ms
  (void)b.read_regs(0x0C, 0x03, 2, 0.0105);             // start of data read (HX), no ST2
  const auto mid = b.read_regs(0x0C, 0x03, 2, 0.0215);  // measurement at 20 ms held back
  EXPECT_EQ(mid[0] | (mid[1] << 8), 10);
  (void)b.read_regs(0x0C, 0x09, 1, 0.0216);             // ST2 releases: 20 ms data appears
  const auto after = b.read_regs(0x0C, 0x02, 3, 0.0217);
  EXPECT_EQ(after[0], 0x01);
  EXPECT_EQ(after[1] | (after[2] << 8), 20);
}

TEST(Eeprom24aa1025, PageWriteWrapsAndWriteCycleNacks) {
  Bus b;
  // Write 4 bytes starting 2 bytes before the end of page 0x0100..0x017F: the last two wrap.
  ASSERT_TRUE(b.write_regs(0x50, {0x01, 0x7E, 0xA0, 0xA1, 0xA2, 0xA3}, 0.0));
  EXPECT_TRUE(b.ee0.busy(0.0049));
  EXPECT_TRUE(b.read_regs(0x50, 0x00, 1, 0.001).empty());  // NACK during T_WC
  EXPECT_TRUE(b.read_regs(0x54, 0x00, 1, 0.002).empty());  // whole chip busy, both blocks
  EXPECT_EQ(b.ee0.busy_nacks(), 2u);
  // Other chip is independent.
  EXPECT_TRUE(b.write_regs(0x51, {0x00, 0x00, 0x55}, 0.001));
  const auto& m = b.ee0.memory();
  EXPECT_EQ(m[0x017E], 0xA0);
  EXPECT_EQ(m[0x017F], 0xA1);
  EXPECT_EQ(m[0x0100], 0xA2);
  EXPECT_EQ(m[0x0101], 0xA3);
  EXPECT_EQ(m[0x0180], 0xFF);  // next page untouched
  EXPECT_EQ(b.ee1.memory()[0], 0x55);
}

TEST(Eeprom24aa1025, BlocksRandomAndSequentialRead) {
  Bus b;
  ASSERT_TRUE(b.write_regs(0x54, {0xFF, 0xFF, 0x11}, 0.0));      // block 1, last byte
  ASSERT_TRUE(b.write_regs(0x54, {0x00, 0x00, 0x22}, 0.01));     // block 1, first byte
  ASSERT_TRUE(b.write_regs(0x50, {0xFF, 0xFF, 0x33}, 0.02));     // block 0, last byte
  EXPECT_EQ(b.ee0.memory()[0x1FFFF], 0x11);
  EXPECT_EQ(b.ee0.memory()[0x10000], 0x22);
  EXPECT_EQ(b.ee0.memory()[0x0FFFF], 0x33);
  // Random read (address write + repeated START) then sequential: rolls over inside the block.
  b.advance(0.03);
  ASSERT_TRUE(b.bus.start(0x54 << 1, 0.03));
  ASSERT_TRUE(b.bus.write(0xFF, 0.03));
  ASSERT_TRUE(b.bus.write(0xFF, 0.03));
  ASSERT_TRUE(b.bus.start((0x54 << 1) | 1, 0.03));
  EXPECT_EQ(b.bus.read(0.03), 0x11);
  EXPECT_EQ(b.bus.read(0.03), 0x22);
  b.bus.stop(0.03);
  EXPECT_EQ(b.ee0.write_cycles(), 3u);  // the random read started no write cycle
  EXPECT_FALSE(b.ee0.busy(0.03));
}

TEST(I2cBus, EmptyAddressNacks) {
  Bus b;
  EXPECT_FALSE(b.bus.start(0x42 << 1, 0.0));
  b.bus.stop(0.0);
  EXPECT_EQ(b.bus.stats().address_nacks, 1u);
}

}  // namespace
}  // namespace bbx::rig
