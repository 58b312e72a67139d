// bbx black box firmware: Arduino Mega 2560 + MPU-9250/AK8963 + 2x 23LC1024 + 2x 24AA1025 + GPS.
// Implements the device of the thesis "Caixa Preta para carros" (chapter 3, Appendix B) with the
// dump of docs/dump-format.md. Serial commands, markers and timing: firmware/README.md.
#include <Arduino.h>
#include <avr/wdt.h>

#include "acquisition.h"
#include "console.h"
#include "defs.h"
#include "ext_eeprom.h"
#include "events.h"
#include "gps.h"
#include "lcd.h"
#include "leds.h"
#include "modes.h"
#include "mpu9250.h"
#include "power.h"
#include "spi_sram.h"
#include "twi_bus.h"
#include "ui.h"

namespace {

using console::out;

enum class Menu : uint8_t { operation, test };
Menu g_menu = Menu::operation;
int8_t g_selected = 1;
bool g_hold = false;   // the LCD shows a mode's outcome until the next button
bool g_boot_ok = true;  // every chip answered at boot (LED 1 steady, else blinking)

void print_reset_cause() {
  const uint8_t m = GPIOR0;
  console::begin_line(m & _BV(WDRF) ? 'W' : 'I');
  out.print(F("reset cause:"));
  if (m & _BV(PORF)) out.print(F(" power-on"));
  if (m & _BV(EXTRF)) out.print(F(" external"));
  if (m & _BV(BORF)) out.print(F(" brown-out"));
  if (m & _BV(WDRF)) out.print(F(" WATCHDOG"));
  if (m & _BV(JTRF)) out.print(F(" jtag"));
  if (m == 0) out.print(F(" none recorded"));
  out.println();
}

void probe_devices() {
  const uint8_t s = sram::begin();
  if (s != 3) g_boot_ok = false;
  console::begin_line(s == 3 ? 'I' : 'E');
  out.print(F("sram 23LC1024: chip0 (D49) "));
  out.print(s & 1 ? F("ok") : F("NOT RESPONDING"));
  out.print(F(", chip1 (D48) "));
  out.println(s & 2 ? F("ok") : F("NOT RESPONDING"));

  uint8_t who = 0;
  twi::Status st;
  const bool imu = mpu::who_am_i(&who, &st);
  if (!imu) g_boot_ok = false;
  console::begin_line(imu ? 'I' : 'E');
  out.print(F("imu MPU-9250 at 0x68: "));
  if (st != twi::Status::ok) {
    out.println(twi::status_name(st));
  } else {
    out.print(F("WHO_AM_I=0x"));
    console::print_hex(who, 2);
    out.println(imu ? F(" ok") : F(" unexpected"));
  }
  if (imu) {
    mpu::write_reg(reg::PWR_MGMT_1, 0x01);
    power::delay_ms(10);
    const twi::Status ms = mpu::mag_init();
    if (ms != twi::Status::ok) g_boot_ok = false;
    console::begin_line(ms == twi::Status::ok ? 'I' : 'E');
    out.print(F("magnetometer AK8963 at 0x0C: "));
    if (ms == twi::Status::ok) {
      out.print(F("WIA=0x48 ASA="));
      out.print(mpu::mag_state.asa[0]);
      out.print(' ');
      out.print(mpu::mag_state.asa[1]);
      out.print(' ');
      out.println(mpu::mag_state.asa[2]);
    } else {
      out.println(twi::status_name(ms));
    }
  }
  const uint8_t e = eeprom_ext::probe_all();
  if (e != 0x0F) g_boot_ok = false;
  console::begin_line(e == 0x0F ? 'I' : 'E');
  out.print(F("eeprom 24AA1025: blocks answering (0x50 0x51 0x54 0x55) mask=0x"));
  console::print_hex(e, 1);
  out.println();
}

void print_ready() {
  console::begin_line('I');
  out.print(F("ready menu="));
  out.print(g_menu == Menu::operation ? F("operation") : F("test"));
  out.println(F(" (o<n> operation, t<n> test, ? status; buttons: up/down select, centre runs)"));
}

void show_menu() { ui::menu(g_menu == Menu::operation, g_selected); }

void print_selection() {
  console::begin_line('I');
  out.print(F("selected "));
  out.print(g_menu == Menu::operation ? 'o' : 't');
  out.println(g_selected);
}

void run_selected(bool operation, int32_t n) {
  ui::running(operation, int8_t(n > 99 ? 0 : n));
  leds::set(leds::kReady, leds::Mode::off);  // off while a mode runs
  if (operation) modes::run_operation(n);
  else modes::run_test(n);
  leds::set(leds::kReady, g_boot_ok ? leds::Mode::on : leds::Mode::blink);
  // o1 and o5 leave their outcome on the screen until a button; the other modes return to the menu.
  g_hold = operation && (n == 1 || n == 5);
  if (!g_hold) show_menu();
  console::begin_line('I');
  out.print(F("mode "));
  out.print(operation ? 'o' : 't');
  out.print(n);
  out.println(F(" finished"));
  print_ready();
}

void set_value(const __FlashStringHelper* name, int32_t v, int32_t lo, int32_t hi, void (*apply)(int32_t)) {
  if (v < lo || v > hi) {
    console::begin_line('E');
    out.print(name);
    out.print(F(" out of range "));
    out.print(lo);
    out.print(F(".."));
    out.println(hi);
    return;
  }
  apply(v);
  acq::print_settings();
}

}  // namespace

void setup() {
  console::begin();
  leds::begin();
  wdt_enable(WDTO_2S);
  console::begin_line('I');
  out.println(F("bbx black box firmware " BBX_FW_VERSION " (ATmega2560 16 MHz, dump format 2)"));
  print_reset_cause();
  twi::begin(400000UL);
  gps::begin();
  events::begin();
  console::begin_line('I');
  out.print(F("device serial="));
  if (events::device.serial == 0xFFFFFFFFUL) out.print(F("not-programmed"));
  else out.print(events::device.serial);
  out.print(F(" events="));
  out.println(events::device.event_counter);
  lcd::begin();  // after the first lines: its power-on wait overlaps the UART output
  ui::lines(F("bbx caixa preta"), F("firmware " BBX_FW_VERSION), F("iniciando..."));
  probe_devices();
  // Thesis section 3.4: power on with the centre button held -> test menu.
  if (console::keypad_now() == console::kBtnCenter) {
    g_menu = Menu::test;
    g_selected = 3;
  }
  console::keypad_sync();
  acq::print_settings();
  print_ready();
  show_menu();
  leds::set(leds::kReady, g_boot_ok ? leds::Mode::on : leds::Mode::blink);
}

void loop() {
  wdt_reset();
  console::Event e;
  if (console::poll(&e)) {
    switch (e.kind) {
      case console::Kind::test_mode: run_selected(false, e.arg); break;
      case console::Kind::op_mode: run_selected(true, e.arg); break;
      case console::Kind::set_accel_threshold:
        set_value(F("A (g)"), e.arg, 1, 7, [](int32_t v) { acq::settings.lim_accel_g = int16_t(v); });
        break;
      case console::Kind::set_gyro_threshold:
        set_value(F("G (dps)"), e.arg, 1, 1999, [](int32_t v) { acq::settings.lim_gyro_dps = int16_t(v); });
        break;
      case console::Kind::set_post_trigger:
        set_value(F("P (samples)"), e.arg, 0, kMpuRecords - 1, [](int32_t v) { acq::settings.post_trigger = uint16_t(v); });
        break;
      case console::Kind::set_ring_mode:
        set_value(F("M"), e.arg, 0, 1, [](int32_t v) { acq::settings.stop_when_full = v == 1; });
        break;
      case console::Kind::set_eeprom_copy:
        set_value(F("E"), e.arg, 0, 2, [](int32_t v) { acq::settings.ee_copy = uint8_t(v); });
        break;
      case console::Kind::set_dlpf:
        set_value(F("D"), e.arg, 0, 6, [](int32_t v) { acq::settings.dlpf = uint8_t(v); });
        break;
      case console::Kind::set_rollover:
        set_value(F("R"), e.arg, 0, 1, [](int32_t v) { acq::settings.rollover = v == 1; });
        break;
      case console::Kind::status: modes::run_test(17); break;
      case console::Kind::button: {
        if (g_hold) {  // the first button after o1/o5 clears their outcome screen
          g_hold = false;
          show_menu();
          break;
        }
        // The list runs top to bottom on the LCD: down = next mode, up = previous, both wrap.
        const int8_t count = g_menu == Menu::operation ? ui::kOperationModes : ui::kTestModes;
        if (e.arg == console::kBtnDown) g_selected = int8_t(g_selected % count + 1);
        if (e.arg == console::kBtnUp) g_selected = int8_t(g_selected == 1 ? count : g_selected - 1);
        if (e.arg == console::kBtnLeft || e.arg == console::kBtnRight) {
          g_menu = g_menu == Menu::operation ? Menu::test : Menu::operation;
          g_selected = 1;
        }
        if (e.arg == console::kBtnCenter) {
          run_selected(g_menu == Menu::operation, g_selected);
        } else {
          print_selection();
          show_menu();
        }
        break;
      }
      case console::Kind::start: console::warn(F("S starts an acquisition inside o1: send o1 first")); break;
      case console::Kind::stop: console::info(F("x: no mode running")); break;
      default: break;
    }
  }
  gps::poll_idle();
  power::idle();
}
