// SPDX-License-Identifier: GPL-3.0-or-later
// The device's own interface on the rig (issue 16): LCD menus and screens driven by keypad
// presses only, the Bluetooth console on UART2, the LEDs and test modes t1/t2/t13/t14. The
// expected screens are the layouts documented in firmware/README.md "LCD"; the LCD text is what
// the rig's HD44780 model decoded from the firmware's pin writes (with zero timing violations).
#include <bbx/parse/dump.hpp>
#include <bbx/rig/cli_specs.hpp>
#include <bbx/rig/rig_run.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <string>
#include <vector>

namespace bbx::rig {
namespace {

using Screen = std::array<std::string, 4>;

std::string pad(std::string s) {
  // The model renders the ROM arrows as 3-byte UTF-8; count glyphs, not bytes.
  std::size_t glyphs = 0;
  for (char c : s) glyphs += (static_cast<unsigned char>(c) & 0xC0u) != 0x80u;
  while (glyphs++ < 20) s.push_back(' ');
  return s;
}

Screen screen(const std::string& a, const std::string& b, const std::string& c = "", const std::string& d = "") {
  return {pad(a), pad(b), pad(c), pad(d)};
}

std::string show(const LcdFrame& f) {
  return "t=" + std::to_string(f.t_s) + "\n|" + f.lines[0] + "|\n|" + f.lines[1] + "|\n|" + f.lines[2] + "|\n|" +
         f.lines[3] + "|";
}

// Index of the first frame at or after `from` showing `s`, or frames.size().
std::size_t find_screen(const std::vector<LcdFrame>& frames, std::size_t from, const Screen& s) {
  for (std::size_t i = from; i < frames.size(); ++i)
    if (frames[i].display_on && frames[i].lines == s) return i;
  return frames.size();
}

// Every expected screen appears, in this order.
void expect_in_order(const std::vector<LcdFrame>& frames, const std::vector<Screen>& expected) {
  std::size_t at = 0;
  for (const Screen& s : expected) {
    const std::size_t i = find_screen(frames, at, s);
    if (i == frames.size()) {
      std::string all;
      for (std::size_t k = at; k < frames.size(); ++k) all += show(frames[k]) + "\n";
      ADD_FAILURE() << "screen not found after frame " << at << ":\n|" << s[0] << "|\n|" << s[1] << "|\n|" << s[2]
                    << "|\n|" << s[3] << "|\nframes from there:\n" << all;
      return;
    }
    at = i + 1;
  }
}

RigParams base(const std::string& scenario) {
  RigParams p;
  p.elf_path = BBX_FIRMWARE_ELF;
  p.scenario_path = BBX_RIG_TEST_DIR "/scenarios/" + scenario;
  return p;
}

bool led_on_in(const std::vector<LedEvent>& log, int led, double t) {
  bool on = false;
  for (const LedEvent& e : log)
    if (e.led == led && e.t_s <= t) on = e.on;
  return on;
}

void press(RigParams& p, double t, Button b) { p.keys.push_back({t, b, 0.1}); }

// Acceptance 1: operation 1 then operation 5, keypad only.
class KeypadOnly : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    RigParams p = base("ui_panel.json");
    p.marker_line.clear();
    p.time_limit_s = 45.0;
    press(p, 1.0, Button::select);  // menu: o1 is selected after reset
    press(p, 2.5, Button::select);  // o1 prompt: start
    press(p, 5.5, Button::up);      // any button stops the recording
    press(p, 8.5, Button::select);  // clears the outcome screen
    for (double t : {9.0, 9.5, 10.0, 10.5}) press(p, t, Button::down);  // o2 .. o5
    press(p, 11.0, Button::select);                                    // o5
    for (double t : {26.0, 28.5, 31.0, 33.5, 36.0, 38.5}) press(p, t, Button::select);  // six poses
    press(p, 41.0, Button::select);  // magnetometer: start
    press(p, 43.0, Button::select);  // magnetometer: finish
    run_ = new RigRun(run_rig(p));
  }
  static void TearDownTestSuite() { delete run_; }
  static inline RigRun* run_ = nullptr;
};

TEST_F(KeypadOnly, NoSerialInputAndNoLcdTimingViolation) {
  EXPECT_EQ(run_->counters.uart0_rx_bytes, 0u);
  EXPECT_EQ(run_->counters.uart2_rx_bytes, 0u);
  EXPECT_EQ(run_->lcd_violation_count, 0u);
  for (const auto& v : run_->lcd_violations) ADD_FAILURE() << v.t_s << ": " << v.what;
  EXPECT_GT(run_->lcd_data_writes, 500u);
  // LED 1 (ready) is off while o1 and o5 run and on at the menu in between.
  EXPECT_TRUE(led_on_in(run_->led_log, 1, 0.9));
  EXPECT_FALSE(led_on_in(run_->led_log, 1, 4.0));
  EXPECT_TRUE(led_on_in(run_->led_log, 1, 8.0));
  EXPECT_FALSE(led_on_in(run_->led_log, 1, 30.0));
  // LED 2 (record) only during the recording (2.5 s .. 5.5 s).
  EXPECT_FALSE(led_on_in(run_->led_log, 2, 2.4));
  EXPECT_TRUE(led_on_in(run_->led_log, 2, 4.0));
  EXPECT_FALSE(led_on_in(run_->led_log, 2, 5.7));
}

TEST_F(KeypadOnly, Operation1FromTheMenuWithLiveStatusAndOutcome) {
  const std::string arrows = "←→";
  expect_in_order(run_->lcd_frames,
                  {screen("== Modo Operacao ==", "→1-Coleta de dados", " 2-Dump EEPROM", arrows + ":menu centro:roda"),
                   screen("o1 Coleta de dados", "Calibrando...", "mantenha parado"),
                   screen("o1 Coleta de dados", "Pronto para gravar", "Centro: inicia", "Esquerda: cancela"),
                   screen("o1 FIM: usuario", "Sem evento", "Copia EEPROM: nao", "Dump: enviando..."),
                   screen("o1 FIM: usuario", "Sem evento", "Copia EEPROM: nao", "Dump pronto: o3"),
                   screen("== Modo Operacao ==", "→1-Coleta de dados", " 2-Dump EEPROM", arrows + ":menu centro:roda"),
                   screen("== Modo Operacao ==", "→5-Calib. de fabrica", " 6-Captura mag.", arrows + ":menu centro:roda")});
  // Live status while recording: the sample count rises, the memory left falls by the same
  // amount (10 ms per sample), the GPS fix of the scenario (3D) shows, no trigger.
  std::vector<std::pair<long, long>> seen;  // samples, tenths of a second left
  for (const LcdFrame& f : run_->lcd_frames) {
    if (f.lines[0] != pad("o1 GRAVANDO  GPS:3D") || f.lines[3] != pad("Gatilho: nao")) continue;
    ASSERT_EQ(f.lines[1].substr(0, 9), "Amostras:") << show(f);
    ASSERT_EQ(f.lines[2].substr(0, 6), "Livre:") << show(f);
    const long n = std::strtol(f.lines[1].c_str() + 9, nullptr, 10);
    const std::string left = f.lines[2].substr(6, 8);  // "  127.0 " seconds
    const double s = std::strtod(left.c_str(), nullptr);
    seen.emplace_back(n, std::lround(s * 10));
  }
  ASSERT_GE(seen.size(), 3u) << "live status frames";
  EXPECT_GT(seen.back().first, seen.front().first + 150);  // about 3 s recorded
  for (const auto& [n, tenths] : seen) {
    EXPECT_LE(n, 300);
    EXPECT_GE(tenths, (12720 - 300) / 10 - 1);
    EXPECT_LE(tenths, 1272);
  }
  // The dump followed on UART0 and parses.
  const auto parsed = bbx::parse::parse_dump(run_->uart0);
  EXPECT_EQ(parsed.error_count(), 0u);
  EXPECT_GT(parsed.imu.samples.size(), 250u);
}

TEST_F(KeypadOnly, Operation5WalksTheFactoryCalibrationPrompts) {
  std::vector<Screen> expected = {screen("o5 Calib. fabrica", "Mantenha parada", "inicio em 10 s"),
                                  screen("o5 Calib. fabrica", "Mantenha parada", "inicio em  1 s"),
                                  screen("o5 Calib. fabrica", "Mantenha parada", "Estatisticas...")};
  const char* const axis[6] = {"Eixo X para cima", "Eixo X para baixo", "Eixo Y para cima",
                               "Eixo Y para baixo", "Eixo Z para cima", "Eixo Z para baixo"};
  for (int k = 0; k < 6; ++k) {
    const std::string head = "o5 Seis pontos " + std::to_string(k + 1) + "/6";
    expected.push_back(screen(head, axis[k], "Botao: mede", "(serial x: aborta)"));
    expected.push_back(screen(head, axis[k], "Medindo...", "(serial x: aborta)"));
  }
  expected.push_back(screen("o5 Magnetometro", "Botao: inicia", "e gire a caixa em", "todas as direcoes"));
  expected.push_back(screen("o5 Magnetometro", "Girando: min/max", "Botao: termina"));
  expected.push_back(screen("o5 Calib. gravada", "EEPROM verificada"));
  expect_in_order(run_->lcd_frames, expected);
  EXPECT_NE(run_->uart0.find("#I factory record stored in the internal EEPROM and verified"), std::string::npos);
}

std::string dump_of(const std::string& capture, std::size_t from = 0) {
  const auto a = capture.find("#[bbx 2]#", from);
  if (a == std::string::npos) return {};
  const auto b = capture.find("#[end]#", a);
  return b == std::string::npos ? std::string{} : capture.substr(a, b + 7 - a);
}

// Acceptance 2: the short crash run commanded over Bluetooth only: its dump (UART2, 9600 Bd)
// equals the dump of the same acquisition asked for afterwards on UART0 (o3).
TEST(Bluetooth, DumpOverUart2IsByteIdenticalToUart0AndParses) {
  RigParams p = base("e2e_short_crash.json");
  p.scenario_serial_uart = 2;            // E0, P200, o1, S all from the phone
  p.extra_serial.push_back({62.0, "o3\n", 0.0});  // after the ~48 s Bluetooth dump
  const RigRun r = run_rig(p);
  ASSERT_EQ(r.run.reason, StopReason::marker);
  EXPECT_EQ(r.counters.uart_baud_mismatch_bytes, 0u);
  const std::string bt = dump_of(r.uart2);
  const std::string usb = dump_of(r.uart0);
  ASSERT_FALSE(bt.empty());
  ASSERT_FALSE(usb.empty());
  EXPECT_EQ(bt.size(), usb.size());
  EXPECT_TRUE(bt == usb) << "Bluetooth and UART0 dumps differ";
  EXPECT_EQ(r.uart0.find("#[bbx 2]#"), r.uart0.rfind("#[bbx 2]#"));  // UART0 had only the o3 dump
  const auto parsed = bbx::parse::parse_dump(r.uart2);
  EXPECT_EQ(parsed.error_count(), 0u);
  EXPECT_TRUE(parsed.end_marker_seen);
  EXPECT_TRUE(parsed.imu.trigger_sample.has_value());
  EXPECT_GT(parsed.imu.samples.size(), 700u);
}

// Acceptance 4: test modes t1, t2, t13, t14 from the USB console.
TEST(TestModes, LedsLcdBluetoothEchoAndAtPassThrough) {
  RigParams p = base("ui_panel.json");
  p.marker_line = "#I t14 end: UART2 back to 9600 Bd";
  p.time_limit_s = 30.0;
  p.extra_serial = {{0.5, "t1\n", 0.0}, {4.0, "x", 0.0}, {4.5, "t2\n", 0.0}, {8.0, "x", 0.0},
                    {8.5, "t13\n", 0.0}, {10.0, "x", 0.0}, {10.5, "t14\n", 0.0}, {11.0, "AT\r\n", 0.0},
                    {12.0, "xxx", 0.0}};
  p.bt_input = {{9.0, "hello BT\n", 0.0}, {11.2, "OK\r\n", 38400.0}};
  const RigRun r = run_rig(p);
  ASSERT_EQ(r.run.reason, StopReason::marker);
  EXPECT_EQ(r.uart0.find("not drive"), std::string::npos);
  // t1: each LED alone for 0.5 s in the order 1..4, then all four, then none.
  const auto t1 = r.uart0.find("#I t1 LEDs");
  ASSERT_NE(t1, std::string::npos);
  std::vector<LedEvent> in_t1;
  for (const LedEvent& e : r.led_log)
    if (e.t_s > 0.5 && e.t_s < 4.0) in_t1.push_back(e);
  double t_on[5] = {0, 0, 0, 0, 0};
  for (int led = 1; led <= 4; ++led) {
    const auto it = std::find_if(in_t1.begin(), in_t1.end(), [&](const LedEvent& e) { return e.led == led && e.on; });
    ASSERT_NE(it, in_t1.end()) << "LED " << led << " never on in t1";
    t_on[led] = it->t_s;
    for (int other = 1; other <= 4; ++other)
      if (other != led) {
        EXPECT_FALSE(led_on_in(r.led_log, other, it->t_s + 0.25)) << led << " with " << other;
      }
  }
  for (int led = 2; led <= 4; ++led) EXPECT_NEAR(t_on[led] - t_on[led - 1], 0.5, 0.01);
  for (int led = 1; led <= 4; ++led) EXPECT_TRUE(led_on_in(r.led_log, led, t_on[4] + 0.75));
  for (int led = 1; led <= 4; ++led) EXPECT_FALSE(led_on_in(r.led_log, led, t_on[4] + 1.25));
  // t2: the three test screens.
  std::string digits[4];
  for (int row = 0; row < 4; ++row)
    for (int c = 0; c < 20; ++c) digits[row].push_back(static_cast<char>('0' + (row * 20 + c) % 10));
  std::string arrows;
  for (int c = 0; c < 20; ++c) arrows += c < 10 ? "←" : "→";
  expect_in_order(r.lcd_frames, {screen("t2 Teste do LCD", "ABCDEFGHIJKLMNOPQRST", "abcdefghijklmnopqrst", "0123456789 !?+-*/=%"),
                                 screen("Setas:", arrows, "Linha 3", "Linha 4"),
                                 Screen{digits[0], digits[1], digits[2], digits[3]}});
  EXPECT_EQ(r.lcd_violation_count, 0u);
  // t13: the module's bytes come back to it and appear on UART0.
  EXPECT_NE(r.uart2.find("hello BT\n"), std::string::npos);
  EXPECT_NE(r.uart0.find("hello BT\n#I t13 end: bytes echoed=9"), std::string::npos);
  // t14: UART0 -> module at 38400 Bd, the module's answer back on UART0.
  EXPECT_NE(r.uart2.find("AT\r\n"), std::string::npos);
  EXPECT_NE(r.uart0.find("OK\r\n"), std::string::npos);
  EXPECT_EQ(r.counters.uart_baud_mismatch_bytes, 0u);
}

TEST(CliSpecs, TimedTextAndKeyPresses) {
  const auto a = parse_timed_text("2.5:o1\\nAT\\r\\n");
  ASSERT_TRUE(a.has_value());
  EXPECT_DOUBLE_EQ(a->t_s, 2.5);
  EXPECT_EQ(a->text, "o1\nAT\r\n");
  EXPECT_FALSE(parse_timed_text("no colon").has_value());
  EXPECT_FALSE(parse_timed_text("-1:x").has_value());
  EXPECT_FALSE(parse_timed_text("1s:x").has_value());
  const auto k = parse_key_press("11:down:0.25");
  ASSERT_TRUE(k.has_value());
  EXPECT_DOUBLE_EQ(k->t_s, 11.0);
  EXPECT_EQ(k->button, Button::down);
  EXPECT_DOUBLE_EQ(k->hold_s, 0.25);
  EXPECT_DOUBLE_EQ(parse_key_press("3:centre")->hold_s, 0.1);
  EXPECT_FALSE(parse_key_press("3:none").has_value());
  EXPECT_FALSE(parse_key_press("3:sideways").has_value());
  EXPECT_FALSE(parse_key_press("3:up:0").has_value());
}

}  // namespace
}  // namespace bbx::rig
