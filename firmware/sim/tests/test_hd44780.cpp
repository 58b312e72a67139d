// SPDX-License-Identifier: GPL-3.0-or-later
// HD44780U model against the datasheet (ADE-207-272: Table 6 execution times, bus timing at
// 5 V, Figure 24 initialisation by instruction, 20x4 DDRAM map), driven at the pin level by a
// test "MCU" with explicit times, independent of the firmware's driver.
#include <bbx/rig/hd44780.hpp>

#include <gtest/gtest.h>

#include <string>

namespace bbx::rig {
namespace {

using Pin = Hd44780::Pin;

// Writes nibbles with chosen timing: setup 100 ns, E high 500 ns, gap 1 us.
struct Bus {
  Hd44780& lcd;
  double t = 0.0;
  double e_high_s = 500e-9;
  void nibble(bool rs, unsigned n) {
    lcd.pin(t, Pin::rs, rs);
    lcd.pin(t, Pin::d4, (n & 1u) != 0);
    lcd.pin(t, Pin::d5, (n & 2u) != 0);
    lcd.pin(t, Pin::d6, (n & 4u) != 0);
    lcd.pin(t, Pin::d7, (n & 8u) != 0);
    t += 100e-9;
    lcd.pin(t, Pin::e, true);
    t += e_high_s;
    lcd.pin(t, Pin::e, false);
    t += 1e-6;
  }
  void byte(bool rs, unsigned b, double wait_s = 50e-6) {
    nibble(rs, b >> 4);
    nibble(rs, b & 0xFu);
    t += wait_s;
  }
  void init() {
    lcd.pin(t, Pin::backlight, true);
    t = 20e-3;
    nibble(false, 0x3);
    t += 4.2e-3;
    nibble(false, 0x3);
    t += 110e-6;
    nibble(false, 0x3);
    t += 50e-6;
    nibble(false, 0x2);
    t += 50e-6;
    byte(false, 0x28);
    byte(false, 0x08);
    byte(false, 0x01, 1.6e-3);
    byte(false, 0x06);
    byte(false, 0x0C);
  }
  void text(const std::string& s) {
    for (char c : s) byte(true, static_cast<unsigned char>(c));
  }
};

TEST(Hd44780, InitialisationByInstructionThenTextOnAllFourLines) {
  Hd44780 lcd(0.01);
  Bus bus{lcd};
  bus.init();
  EXPECT_TRUE(lcd.four_bit());
  // DDRAM order: line 1 (0x00), line 3 (0x14), line 2 (0x40), line 4 (0x54).
  bus.byte(false, 0x80 | 0x00);
  bus.text("line one............");
  bus.byte(false, 0x80 | 0x40);
  bus.text("line two");
  bus.byte(false, 0x80 | 0x14);
  bus.text("line three");
  bus.byte(false, 0x80 | 0x54);
  bus.text("four");
  bus.byte(true, 0x7E);
  bus.byte(true, 0x7F);
  const LcdFrame f = lcd.screen();
  EXPECT_TRUE(f.display_on);
  EXPECT_TRUE(f.backlight);
  EXPECT_EQ(f.lines[0], "line one............");
  EXPECT_EQ(f.lines[1], "line two            ");
  EXPECT_EQ(f.lines[2], "line three          ");
  EXPECT_EQ(f.lines[3], "four→←              ");
  EXPECT_EQ(lcd.violation_count(), 0u);
}

TEST(Hd44780, AddressCounterRunsFromLineOneIntoLineThreeThenLineTwo) {
  Hd44780 lcd;
  Bus bus{lcd};
  bus.init();
  std::string s;
  for (int i = 0; i < 60; ++i) s.push_back(static_cast<char>('A' + i % 26));
  bus.text(s);  // 0x00..0x27 then 0x40.. in 2-line mode
  const LcdFrame f = lcd.screen();
  EXPECT_EQ(f.lines[0], s.substr(0, 20));
  EXPECT_EQ(f.lines[2], s.substr(20, 20));
  EXPECT_EQ(f.lines[1], s.substr(40, 20));
  EXPECT_EQ(lcd.violation_count(), 0u);
}

TEST(Hd44780, ByteSentWhileBusyIsReportedAndIgnored) {
  Hd44780 lcd;
  Bus bus{lcd};
  bus.init();
  bus.byte(true, 'A', 0.0);  // next transfer starts ~2 us later: still inside the 37 us
  bus.byte(true, 'B');
  EXPECT_EQ(lcd.screen().lines[0].substr(0, 2), "A ");
  ASSERT_GE(lcd.violation_count(), 1u);
  EXPECT_NE(lcd.violations().front().what.find("busy"), std::string::npos);
}

TEST(Hd44780, ClearNeedsItsLongExecutionTime) {
  Hd44780 lcd;
  Bus bus{lcd};
  bus.init();
  bus.byte(false, 0x01, 100e-6);  // clear: 1.52 ms, only 100 us waited
  bus.byte(true, 'Z');
  EXPECT_EQ(lcd.violation_count(), 1u);
  EXPECT_EQ(lcd.screen().lines[0][0], ' ');
}

TEST(Hd44780, ShortEnablePulseAndEarlyPowerOnAreReported) {
  Hd44780 lcd;
  Bus bus{lcd};
  bus.t = 5e-3;
  bus.nibble(false, 0x3);  // before the 15 ms power-on wait
  ASSERT_EQ(lcd.violation_count(), 1u);
  EXPECT_NE(lcd.violations()[0].what.find("power-on"), std::string::npos);
  Hd44780 lcd2;
  Bus bus2{lcd2};
  bus2.init();
  bus2.e_high_s = 100e-9;  // PWEH 230 ns
  bus2.byte(true, 'x');
  EXPECT_EQ(lcd2.violation_count(), 2u);
  EXPECT_NE(lcd2.violations()[0].what.find("PWEH"), std::string::npos);
}

TEST(Hd44780, DataChangingWithTheFallingEdgeIsAHoldViolation) {
  Hd44780 lcd;
  Bus bus{lcd};
  bus.init();
  lcd.pin(bus.t, Pin::rs, true);
  bus.t += 100e-9;
  lcd.pin(bus.t, Pin::e, true);
  bus.t += 500e-9;
  lcd.pin(bus.t, Pin::e, false);
  lcd.pin(bus.t, Pin::d4, true);  // DB4 was 0 (0x0C); same instant as E fell
  EXPECT_EQ(lcd.violation_count(), 1u);
  EXPECT_NE(lcd.violations()[0].what.find("hold"), std::string::npos);
}

TEST(Hd44780, FramesAreScreensThatStayedLongerThanTheSettleTime) {
  Hd44780 lcd(0.05);
  Bus bus{lcd};
  bus.init();
  bus.text("abc");  // written within a few hundred us: one frame, not three
  bus.t += 0.1;
  bus.byte(false, 0x80);
  bus.text("xyz");
  lcd.finish(bus.t + 0.1);
  ASSERT_GE(lcd.frames().size(), 2u);
  const auto& fr = lcd.frames();
  EXPECT_EQ(fr[fr.size() - 2].lines[0].substr(0, 3), "abc");
  EXPECT_EQ(fr.back().lines[0].substr(0, 3), "xyz");
  for (const auto& f : fr) EXPECT_NE(f.lines[0].substr(0, 3), "ab ");
}

}  // namespace
}  // namespace bbx::rig
