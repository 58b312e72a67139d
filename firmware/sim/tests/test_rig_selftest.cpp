// SPDX-License-Identifier: GPL-3.0-or-later
// Runs tests/avr/rig_selftest.cpp (built with avr-gcc + the Arduino core) on simavr with the
// virtual board and checks what the AVR observed, and what the chips stored, against the
// datasheets: I2C scan, MPU-9250 data-ready rate and burst data, AK8963 bypass/fuse ROM/data,
// 23LC1024 mode register and sequential wrap, 24AA1025 page wrap and write-cycle NACKs, UART0 and
// UART3 input, keypad ADC level.
#include <bbx/rig/board.hpp>
#include <bbx/rig/keypad.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#ifndef BBX_RIG_SELFTEST_ELF
#error "BBX_RIG_SELFTEST_ELF must name the AVR self-test ELF"
#endif

namespace bbx::rig {
namespace {

// Known truth the AVR must read back through the real Wire/TWI path.
class TableSignals final : public SensorSignals {
 public:
  MpuReading mpu_sample(double t_s, const MpuConfig& cfg) override {
    MpuReading r;
    const auto ms = static_cast<std::int16_t>(std::lround(t_s * 1000.0));
    r.accel_raw = {ms, static_cast<std::int16_t>(-ms), static_cast<std::int16_t>(cfg.accel_fs_code)};
    r.temp_raw = 0x1234;
    r.gyro_raw = {static_cast<std::int16_t>(cfg.gyro_fs_code), static_cast<std::int16_t>(cfg.dlpf_cfg), -32768};
    return r;
  }
  MagReading mag_sample(double, const MagConfig& cfg) override {
    MagReading r;
    r.h_raw = {100, -200, static_cast<std::int16_t>(cfg.bits16 ? 16 : 14)};
    return r;
  }
  [[nodiscard]] std::array<std::uint8_t, 6> mpu_self_test_codes() const override {
    return {0xA8, 0xAC, 0xB0, 0x66, 0x68, 0x70};
  }
  [[nodiscard]] std::array<std::uint8_t, 3> mag_asa() const override { return {179, 180, 167}; }
};

std::string line_with(const std::string& out, const std::string& prefix) {
  std::istringstream in(out);
  std::string l;
  while (std::getline(in, l)) {
    if (!l.empty() && l.back() == '\r') l.pop_back();
    if (l.rfind(prefix, 0) == 0) return l;
  }
  return {};
}

std::string field(const std::string& line, const std::string& key) {
  const auto p = line.find(" " + key + "=");
  if (p == std::string::npos) return {};
  const auto b = p + key.size() + 2;
  return line.substr(b, line.find(' ', b) - b);
}

class RigSelftest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    signals_ = new TableSignals;
    board_ = new Board(BoardConfig{}, *signals_);
    board_->load_elf(BBX_RIG_SELFTEST_ELF);
    board_->queue_uart_input(3, 0.2, "$GPRMC,123519,A,1546.0,S,04752.0,W,000.0,000.0,141226,,,A*6C\r\n", 9600);
    board_->queue_uart_input(0, 2.5, "hello rig\n", 115200);
    board_->queue_keypad_mv(2.6, keypad_mv(Button::left));
    board_->queue_uart_input(0, 2.7, "adc\n", 115200);
    board_->queue_uart_input(0, 2.8, "end\n", 115200);
    StopCondition stop;
    stop.time_limit_s = 10.0;
    result_ = board_->run(stop);
    out_ = board_->uart0_output();
  }
  static void TearDownTestSuite() {
    delete board_;
    delete signals_;
  }
  void TearDown() override {
    if (HasFailure()) std::fprintf(stderr, "UART0 capture:\n%s\n", out_.c_str());
  }
  static inline TableSignals* signals_ = nullptr;
  static inline Board* board_ = nullptr;
  static inline RunResult result_;
  static inline std::string out_;
};

TEST_F(RigSelftest, StopsOnMarker) {
  EXPECT_EQ(result_.reason, StopReason::marker);
  EXPECT_GT(result_.simulated_s, 2.8);
  EXPECT_LT(result_.simulated_s, 3.0);
}

TEST_F(RigSelftest, I2cScanSeesEepromsAndMpuButNotAk8963BeforeBypass) {
  EXPECT_EQ(line_with(out_, "scan "), "scan 50 51 54 55 68");
  EXPECT_EQ(line_with(out_, "scan bypass"), "scan bypass 0C 50 51 54 55 68");
}

TEST_F(RigSelftest, MpuIdentityAndFactorySelfTestCodes) {
  const auto l = line_with(out_, "mpu ");
  EXPECT_EQ(field(l, "who"), "71");
  EXPECT_EQ(field(l, "st"), "A8ACB0666870");
}

TEST_F(RigSelftest, DataReadyAt100HzThroughInt4AndConsistentBurst) {
  const auto l = line_with(out_, "int ");
  // 1000 ms of millis() at 100 Hz: 99..101 data-ready interrupts serviced.
  const int n = std::stoi(field(l, "count"));
  EXPECT_GE(n, 99);
  EXPECT_LE(n, 101);
  EXPECT_EQ(field(l, "bad"), "0");
  const std::string d = field(l, "last");
  ASSERT_EQ(d.size(), 28u);
  const auto word = [&](int i) { return static_cast<std::int16_t>(std::stoul(d.substr(static_cast<std::size_t>(4 * i), 4), nullptr, 16)); };
  EXPECT_EQ(word(0), -word(1));      // ax = -ay: one sample instant (burst consistency)
  EXPECT_GE(word(0), 1000);          // latched after one second of runtime
  EXPECT_EQ(word(0) % 10, 0);        // ticks on the 1 kHz / (1 + 9) grid from t = 0
  EXPECT_EQ(word(2), 2);             // ACCEL_FS_SEL = 2 reached the signal source
  EXPECT_EQ(word(3), 0x1234);        // TEMP_OUT
  EXPECT_EQ(word(4), 3);             // GYRO_FS_SEL = 3
  EXPECT_EQ(word(5), 3);             // DLPF_CFG = 3
  EXPECT_EQ(word(6), -32768);
}

TEST_F(RigSelftest, Ak8963InBypassFuseRomAndContinuousData) {
  const auto l = line_with(out_, "ak ");
  EXPECT_EQ(field(l, "wia"), "48");
  EXPECT_EQ(field(l, "asa"), "B3B4A7");  // 179 180 167
  // 25 ms after entering continuous mode 2 the 10 ms measurement was overwritten unread by the
  // 20 ms one: ST1 = DRDY | DOR. HX=100, HY=-200, HZ=16 little-endian, ST2 = BITM.
  EXPECT_EQ(field(l, "data"), "03640038FF100010");
}

TEST_F(RigSelftest, SramModeRegisterAndSequentialWrapBothChips) {
  EXPECT_EQ(line_with(out_, "sram chip=0"), "sram chip=0 mode=40 read=1011121314151617");
  EXPECT_EQ(line_with(out_, "sram chip=1"), "sram chip=1 mode=40 read=2021222324252627");
  EXPECT_EQ(board_->sram(0)[0x1FFFC], 0x10);
  EXPECT_EQ(board_->sram(0)[0x00003], 0x17);
  EXPECT_EQ(board_->sram(1)[0x1FFFF], 0x23);
  EXPECT_EQ(board_->sram(1)[0x00000], 0x24);
}

TEST_F(RigSelftest, EepromPageWrapAckPollingAndSecondChipBlock1) {
  const auto l = line_with(out_, "eeprom ");
  EXPECT_EQ(field(l, "wr"), "0");
  EXPECT_GT(std::stoi(field(l, "polls")), 0);  // NACKed while the write cycle ran
  const int busy_us = std::stoi(field(l, "busy_us"));
  EXPECT_GE(busy_us, 4900);  // T_WC = 5 ms from STOP (minus the last poll's bus time)
  EXPECT_LE(busy_us, 5600);
  // Sequential read from 0x007C: C0..C3, then 0x0080.. is the next page, still erased.
  EXPECT_EQ(field(l, "read"), "C0C1C2C3FFFFFFFF");
  const auto& m = board_->eeprom(0);
  EXPECT_EQ(m[0x0000], 0xC4);  // the 5th byte wrapped to the page start
  EXPECT_EQ(m[0x000B], 0xCF);
  EXPECT_EQ(m[0x0080], 0xFF);
  EXPECT_EQ(field(l, "wr2"), "0");
  EXPECT_EQ(board_->eeprom(1)[0x11234], 0x5A);
}

TEST_F(RigSelftest, UartInputsAndKeypad) {
  EXPECT_EQ(line_with(out_, "gps "), "gps $GPRMC,123519,A,1546.0,S,04752.0,W,000.0,000.0,141226,,,A*6C");
  EXPECT_EQ(line_with(out_, "echo "), "echo hello rig");
  // 2500 mV on a 5000 mV AVCC reference: 1023 * 0.5 = 511 (+-1 LSB).
  const int adc = std::stoi(field(line_with(out_, "adc "), "a0"));
  EXPECT_NEAR(adc, 511, 1);
}

TEST_F(RigSelftest, DeviceCountersAgree) {
  const BoardCounters c = board_->counters();
  EXPECT_GE(c.eeprom_busy_nacks, 1u);
  EXPECT_EQ(c.eeprom_write_cycles, 2u);
  EXPECT_EQ(c.spi_mode_errors, 0u);
  EXPECT_EQ(c.spi_both_selected, 0u);
  EXPECT_EQ(c.sram_protocol_errors, 0u);
  EXPECT_GT(c.mpu_int_status_reads, 98u);
  EXPECT_GE(c.mag_measurements, 1u);
}

}  // namespace
}  // namespace bbx::rig
