// SPDX-License-Identifier: GPL-3.0-or-later
#include <bbx/rig/ak8963.hpp>
#include <bbx/rig/board.hpp>
#include <bbx/rig/eeprom_24aa1025.hpp>
#include <bbx/rig/i2c_bus.hpp>
#include <bbx/rig/mpu9250.hpp>
#include <bbx/rig/sram_23lc1024.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <stdexcept>

extern "C" {
#include <avr_adc.h>
#include <avr_extint.h>
#include <avr_ioport.h>
#include <avr_spi.h>
#include <avr_twi.h>
#include <avr_uart.h>
#include <sim_avr.h>
#include <sim_elf.h>
#include <sim_io.h>
#include <sim_irq.h>
#include <avr_eeprom.h>
}

namespace bbx::rig {
namespace {

// ATmega2560 data-space addresses (datasheet 2549Q, register summary).
constexpr avr_io_addr_t spcr_addr = 0x4C;                     // SPCR: DORD bit 5, CPOL 3, CPHA 2
constexpr avr_io_addr_t ucsra_addr[4] = {0xC0, 0xC8, 0xD0, 0x130};
constexpr avr_io_addr_t ubrrl_addr[4] = {0xC4, 0xCC, 0xD4, 0x134};
constexpr int bits_per_byte_simavr = 11;  // simavr's receiver paces one byte per 11 bit times
constexpr int int_pin_extint = 4;         // D2 = PE4 = INT4
constexpr int pps_pin_extint = 5;         // D3 = PE5 = INT5 (GPS PPS, firmware v2)

// simavr logs through a process-wide hook; route it to stderr so stdout stays clean.
void rig_logger(avr_t* avr, const int level, const char* format, va_list ap) {
  const int limit = avr != nullptr ? static_cast<int>(avr->log) : static_cast<int>(LOG_ERROR);
  if (level > limit) return;
  std::vfprintf(stderr, format, ap);
}

avr_irq_t* find_irq(avr_t* avr, std::uint32_t ctl_a, std::uint32_t ctl_b, int index) {
  avr_irq_t* irq = avr_io_getirq(avr, ctl_a, index);
  if (irq == nullptr) irq = avr_io_getirq(avr, ctl_b, index);
  return irq;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size()))) - 1u;
  return v[std::min(i, v.size() - 1u)];
}

}  // namespace

struct Board::Impl {
  struct UartFeed {
    Impl* board = nullptr;
    int index = 0;
    avr_irq_t* input = nullptr;
    bool xoff = false;
    bool armed = false;
    std::deque<std::uint8_t> bytes;
    double baud = 9600.0;
    std::uint64_t delivered = 0;
  };
  struct Stimulus {
    double t_s = 0.0;
    int uart = -1;  // -1: keypad, -2: GPS PPS pin (D3 = PE5)
    std::string bytes;
    double baud = 0.0;
    int millivolts = 0;
  };

  BoardConfig cfg;
  SensorSignals& signals;
  Mpu9250 mpu;
  Ak8963 ak;
  Eeprom24aa1025 ee0;
  Eeprom24aa1025 ee1;
  Sram23lc1024 sram0;
  Sram23lc1024 sram1;
  I2cBus bus;

  avr_t* avr = nullptr;
  avr_irq_t* twi_in = nullptr;
  avr_irq_t* spi_in = nullptr;
  avr_irq_t* int_pin = nullptr;
  avr_irq_t* adc0 = nullptr;
  avr_irq_t* pps_pin = nullptr;
  UartFeed feed[4];

  std::vector<Stimulus> stimuli;  // sorted by time at run()
  std::size_t next_stimulus = 0;

  std::string uart0_out;
  std::string uart2_out;
  Hd44780 lcd;
  std::vector<LedEvent> leds;
  std::string line;
  std::string marker;
  bool marker_hit = false;
  std::string duty_begin, duty_end;
  bool duty_active = true;
  std::uint64_t duty_start_cycle = 0, duty_start_awake = 0;
  std::uint64_t duty_stop_cycle = 0, duty_stop_awake = 0;
  bool duty_stopped = false;
  std::chrono::steady_clock::time_point duty_wall0{}, duty_wall1{};
  std::clock_t duty_cpu0 = 0, duty_cpu1 = 0;
  bool int_level = false;

  // Cycle accounting (duty).
  std::uint64_t sleep_cycles = 0;
  std::uint64_t rise_cycle = 0;
  bool have_rise = false;
  std::uint64_t rise_awake = 0;
  bool awaiting_sleep = false;
  bool awaiting_ack = false;
  std::vector<double> window_awake;
  std::vector<double> service_us;
  std::vector<double> ack_us;

  BoardCounters count;

  Impl(const BoardConfig& c, SensorSignals& s)
      : cfg(c), signals(s), mpu(s, c.who_am_i), ak(s, mpu), ee0(0, c.eeprom_write_cycle_s),
        ee1(1, c.eeprom_write_cycle_s), sram0(c.seed * 2u + 1u), sram1(c.seed * 2u + 2u),
        lcd(c.lcd_settle_s) {
    if (cfg.imu_present) {
      bus.attach(mpu);
      bus.attach(ak);
    }
    bus.attach(ee0);
    bus.attach(ee1);
    for (int i = 0; i < 4; ++i) {
      feed[i].board = this;
      feed[i].index = i;
    }
  }

  ~Impl() {
    if (avr != nullptr) {
      avr_terminate(avr);
      std::free(avr);
    }
  }

  [[nodiscard]] double now_s() const {
    return static_cast<double>(avr->cycle) / static_cast<double>(avr->frequency);
  }
  [[nodiscard]] avr_cycle_count_t cycle_at(double t_s) const {
    const auto c = static_cast<avr_cycle_count_t>(std::ceil(t_s * static_cast<double>(avr->frequency)));
    return std::max<avr_cycle_count_t>(c, avr->cycle + 1u);
  }
  [[nodiscard]] std::uint64_t awake_cycles() const { return avr->cycle - sleep_cycles; }

  // Events of both chips in time order: the signal source's clock never runs backwards.
  void advance_devices(double t_s) {
    if (!cfg.imu_present) return;
    for (;;) {
      const auto a = mpu.next_event_s();
      const auto b = ak.next_event_s();
      const bool mpu_due = a && *a <= t_s, ak_due = b && *b <= t_s;
      if (!mpu_due && !ak_due) return;
      if (mpu_due && (!ak_due || *a <= *b)) mpu.advance_to(*a);
      else ak.advance_to(*b);
    }
  }

  void update_int_pin() {
    const bool level = cfg.imu_present && mpu.int_pin_high();
    if (level == int_level) return;
    int_level = level;
    avr_raise_irq(int_pin, level ? 1u : 0u);
    if (!duty_active) {
      have_rise = awaiting_sleep = awaiting_ack = false;
      return;
    }
    if (level) {
      const std::uint64_t awake = awake_cycles();
      if (have_rise && avr->cycle > rise_cycle)
        window_awake.push_back(static_cast<double>(awake - rise_awake) /
                               static_cast<double>(avr->cycle - rise_cycle));
      have_rise = true;
      rise_cycle = avr->cycle;
      rise_awake = awake;
      awaiting_sleep = true;
      awaiting_ack = true;
    } else if (awaiting_ack) {
      ack_us.push_back(cycles_to_us(avr->cycle - rise_cycle));
      awaiting_ack = false;
    }
  }

  [[nodiscard]] double cycles_to_us(std::uint64_t c) const {
    return static_cast<double>(c) * 1e6 / static_cast<double>(avr->frequency);
  }

  void reschedule_devices() {
    if (!cfg.imu_present) return;
    std::optional<double> next = mpu.next_event_s();
    const auto n2 = ak.next_event_s();
    if (n2 && (!next || *n2 < *next)) next = n2;
    avr_cycle_timer_cancel(avr, &Impl::on_device_timer, this);
    if (next) avr_cycle_timer_register(avr, cycle_at(*next) - avr->cycle, &Impl::on_device_timer, this);
  }

  static avr_cycle_count_t on_device_timer(avr_t*, avr_cycle_count_t, void* param) {
    auto* s = static_cast<Impl*>(param);
    s->advance_devices(s->now_s());
    s->update_int_pin();
    s->reschedule_devices();
    return 0;
  }

  static void on_twi(avr_irq_t*, std::uint32_t value, void* param) {
    auto* s = static_cast<Impl*>(param);
    avr_twi_msg_irq_t m;
    m.u.v = value;
    const double t = s->now_s();
    s->advance_devices(t);
    const std::uint8_t msg = m.u.twi.msg;
    const std::uint8_t addr = m.u.twi.addr;
    if ((msg & TWI_COND_STOP) != 0) {
      s->bus.stop(t);
    } else if ((msg & TWI_COND_START) != 0) {
      const bool ack = s->bus.start(addr, t);
      avr_raise_irq(s->twi_in, avr_twi_irq_msg(TWI_COND_ACK, addr, ack ? 1 : 0));
    } else if ((msg & TWI_COND_WRITE) != 0) {
      const bool ack = s->bus.write(m.u.twi.data, t);
      avr_raise_irq(s->twi_in, avr_twi_irq_msg(TWI_COND_ACK, addr, ack ? 1 : 0));
    } else if ((msg & TWI_COND_READ) != 0) {
      const std::uint8_t byte = s->bus.read(t);
      avr_raise_irq(s->twi_in, avr_twi_irq_msg(TWI_COND_READ, addr, byte));
    }
    s->update_int_pin();
    s->reschedule_devices();
  }

  static void on_spi(avr_irq_t*, std::uint32_t value, void* param) {
    auto* s = static_cast<Impl*>(param);
    const auto mosi = static_cast<std::uint8_t>(value & 0xFFu);
    ++s->count.spi_bytes;
    const std::uint8_t spcr = s->avr->data[spcr_addr];
    const bool cpol = (spcr & 0x08u) != 0, cpha = (spcr & 0x04u) != 0, lsb_first = (spcr & 0x20u) != 0;
    const bool mode_ok = cpol == cpha && !lsb_first;  // 23LC1024: SPI mode 0 or 3, MSB first
    if (!mode_ok) ++s->count.spi_mode_errors;
    std::uint8_t miso = 0xFF;
    const bool a = s->sram0.selected(), b = s->sram1.selected();
    if (a && b) ++s->count.spi_both_selected;
    if (!a && !b) ++s->count.spi_bytes_unselected;
    if (a) miso &= s->sram0.transfer(mode_ok ? mosi : static_cast<std::uint8_t>(~mosi));
    if (b) miso &= s->sram1.transfer(mode_ok ? mosi : static_cast<std::uint8_t>(~mosi));
    avr_raise_irq(s->spi_in, miso);
  }

  static void on_cs0(avr_irq_t*, std::uint32_t value, void* param) {
    static_cast<Impl*>(param)->sram0.select(value == 0);
  }
  static void on_cs1(avr_irq_t*, std::uint32_t value, void* param) {
    static_cast<Impl*>(param)->sram1.select(value == 0);
  }

  static void on_uart0_out(avr_irq_t*, std::uint32_t value, void* param) {
    auto* s = static_cast<Impl*>(param);
    const auto c = static_cast<char>(value & 0xFFu);
    s->uart0_out.push_back(c);
    ++s->count.uart0_tx_bytes;
    if (c == '\n') {
      if (!s->line.empty() && s->line.back() == '\r') s->line.pop_back();
      if (!s->marker.empty() && s->line == s->marker) s->marker_hit = true;
      if (!s->duty_active && !s->duty_stopped && !s->duty_begin.empty() &&
          s->line.rfind(s->duty_begin, 0) == 0)
        s->start_duty();
      else if (s->duty_active && !s->duty_end.empty() && s->line.rfind(s->duty_end, 0) == 0)
        s->stop_duty();
      s->line.clear();
    } else if (s->line.size() < 4096) {
      s->line.push_back(c);
    }
  }

  static void on_uart2_out(avr_irq_t*, std::uint32_t value, void* param) {
    auto* s = static_cast<Impl*>(param);
    s->uart2_out.push_back(static_cast<char>(value & 0xFFu));
    ++s->count.uart2_tx_bytes;
  }

  // Port A = the LCD bus: PA0 E, PA1 RS, PA2 R/W, PA3 backlight, PA4-PA7 DB4-DB7 (Defs.h LCD_E 1,
  // LCD_RS 2, LCD_RW 4, LCD_BL 8 as bits of one port; the data nibble in the upper half).
  struct PinHook {
    Impl* board = nullptr;
    int bit = 0;
  };
  PinHook lcd_hooks[8];
  PinHook led_hooks[4];
  static void on_lcd_pin(avr_irq_t*, std::uint32_t value, void* param) {
    auto* h = static_cast<PinHook*>(param);
    static constexpr Hd44780::Pin map[8] = {Hd44780::Pin::e,  Hd44780::Pin::rs, Hd44780::Pin::rw,
                                            Hd44780::Pin::backlight, Hd44780::Pin::d4, Hd44780::Pin::d5,
                                            Hd44780::Pin::d6, Hd44780::Pin::d7};
    h->board->lcd.pin(h->board->now_s(), map[h->bit], value != 0);
  }
  static void on_led_pin(avr_irq_t*, std::uint32_t value, void* param) {
    auto* h = static_cast<PinHook*>(param);
    Impl* s = h->board;
    const bool on = value != 0;
    bool last = false;
    for (auto it = s->leds.rbegin(); it != s->leds.rend(); ++it)
      if (it->led == h->bit + 1) {
        last = it->on;
        break;
      }
    if (on != last) s->leds.push_back({s->now_s(), h->bit + 1, on});
  }

  void start_duty() {
    duty_active = true;
    duty_start_cycle = avr->cycle;
    duty_start_awake = awake_cycles();
    duty_wall0 = std::chrono::steady_clock::now();
    duty_cpu0 = std::clock();
  }
  void stop_duty() {
    duty_active = false;
    duty_stopped = true;
    have_rise = awaiting_sleep = awaiting_ack = false;
    duty_stop_cycle = avr->cycle;
    duty_stop_awake = awake_cycles();
    duty_wall1 = std::chrono::steady_clock::now();
    duty_cpu1 = std::clock();
  }

  static void on_xoff(avr_irq_t*, std::uint32_t value, void* param) {
    static_cast<UartFeed*>(param)->xoff = value != 0;
  }

  static void on_sleep(avr_t* avr, avr_cycle_count_t how_long) {
    auto* s = static_cast<Impl*>(avr->custom.data);
    s->sleep_cycles += how_long + 1u;  // simavr then advances the clock by 1 + how_long
    if (s->awaiting_sleep && s->duty_active) {
      s->service_us.push_back(s->cycles_to_us(avr->cycle - s->rise_cycle));
      s->awaiting_sleep = false;
    }
  }

  [[nodiscard]] double firmware_baud(int uart) const {
    const std::uint32_t ubrr = avr->data[ubrrl_addr[uart]] |
                               (static_cast<std::uint32_t>(avr->data[ubrrl_addr[uart] + 1u] & 0x0Fu) << 8);
    const bool u2x = (avr->data[ucsra_addr[uart]] & 0x02u) != 0;
    return static_cast<double>(avr->frequency) / ((u2x ? 8.0 : 16.0) * (ubrr + 1.0));
  }

  static avr_cycle_count_t on_uart_feed(avr_t* avr, avr_cycle_count_t when, void* param) {
    auto* f = static_cast<UartFeed*>(param);
    Impl* s = f->board;
    const auto byte_cycles = static_cast<avr_cycle_count_t>(
        std::llround(bits_per_byte_simavr * static_cast<double>(avr->frequency) / f->baud));
    if (f->bytes.empty()) {
      f->armed = false;
      return 0;
    }
    if (f->xoff) return when + byte_cycles;  // receiver FIFO full: hold the line
    const double fw = s->firmware_baud(f->index);
    if (std::fabs(fw - f->baud) > 0.03 * f->baud) ++s->count.uart_baud_mismatch_bytes;
    avr_raise_irq(f->input, f->bytes.front());
    f->bytes.pop_front();
    ++f->delivered;
    if (f->bytes.empty()) {
      f->armed = false;
      return 0;
    }
    return when + byte_cycles;
  }

  static avr_cycle_count_t on_stimulus(avr_t*, avr_cycle_count_t, void* param) {
    auto* s = static_cast<Impl*>(param);
    const double t = s->now_s();
    while (s->next_stimulus < s->stimuli.size() && s->stimuli[s->next_stimulus].t_s <= t) {
      Stimulus& e = s->stimuli[s->next_stimulus++];
      if (e.uart == -2) {
        avr_raise_irq(s->pps_pin, e.millivolts != 0 ? 1u : 0u);
      } else if (e.uart < 0) {
        avr_raise_irq(s->adc0, static_cast<std::uint32_t>(e.millivolts));
      } else {
        UartFeed& f = s->feed[e.uart];
        f.baud = e.baud;
        f.bytes.insert(f.bytes.end(), e.bytes.begin(), e.bytes.end());
        if (!f.armed) {
          f.armed = true;
          avr_cycle_timer_register(s->avr, 1, &Impl::on_uart_feed, &f);
        }
      }
    }
    s->arm_stimulus();
    return 0;
  }

  void arm_stimulus() {
    avr_cycle_timer_cancel(avr, &Impl::on_stimulus, this);
    if (next_stimulus < stimuli.size())
      avr_cycle_timer_register(avr, cycle_at(stimuli[next_stimulus].t_s) - avr->cycle,
                               &Impl::on_stimulus, this);
  }

  void load(const std::string& path) {
    avr_global_logger_set(&rig_logger);
    elf_firmware_t fw{};
    if (elf_read_firmware(path.c_str(), &fw) != 0)
      throw std::runtime_error("bbx-rig: cannot read firmware ELF '" + path + "'");
    std::snprintf(fw.mmcu, sizeof fw.mmcu, "%s", "atmega2560");
    fw.frequency = cfg.frequency_hz;
    fw.vcc = fw.avcc = fw.aref = 5000;  // Mega 2560: 5 V supply, AVCC reference for analogRead
    avr = avr_make_mcu_by_name(fw.mmcu);
    if (avr == nullptr) throw std::runtime_error("bbx-rig: simavr has no atmega2560 core");
    avr_init(avr);
    avr->log = static_cast<std::uint8_t>(cfg.simavr_log_level & 0x0F);
    avr_load_firmware(avr, &fw);
    std::free(fw.flash);
    std::free(fw.eeprom);
    avr->frequency = cfg.frequency_hz;
    avr->vcc = avr->avcc = avr->aref = 5000;
    avr->custom.data = this;
    avr->sleep = &Impl::on_sleep;  // the default paces a sleeping core to wall-clock time
    if (cfg.device_serial) {
      // What a programmer writes at manufacture (firmware/README.md "Events and locking"): the
      // serial at internal EEPROM 0x202 (little-endian), the rest of the device record erased.
      std::uint8_t b[4];
      for (int i = 0; i < 4; ++i) b[i] = static_cast<std::uint8_t>(*cfg.device_serial >> (8 * i));
      avr_eeprom_desc_t d{b, 0x202, 4};
      avr_ioctl(avr, AVR_IOCTL_EEPROM_SET, &d);
    }
    wire();
  }

  void wire() {
    for (int i = 0; i < 4; ++i) {
      std::uint32_t flags = 0;  // no coloured stdout echo, no usleep() on RX polls
      const char name = static_cast<char>('0' + i);
      avr_ioctl(avr, static_cast<std::uint32_t>(AVR_IOCTL_UART_SET_FLAGS(name)), &flags);
      const auto ctl = static_cast<std::uint32_t>(AVR_IOCTL_UART_GETIRQ(name));
      feed[i].input = avr_io_getirq(avr, ctl, UART_IRQ_INPUT);
      avr_irq_t* xoff = avr_io_getirq(avr, ctl, UART_IRQ_OUT_XOFF);
      if (feed[i].input == nullptr || xoff == nullptr)
        throw std::runtime_error("bbx-rig: simavr atmega2560 lacks UART" + std::to_string(i));
      avr_irq_register_notify(xoff, &Impl::on_xoff, &feed[i]);
    }
    avr_irq_t* u0 = avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT);
    avr_irq_register_notify(u0, &Impl::on_uart0_out, this);
    avr_irq_t* u2 = avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('2'), UART_IRQ_OUTPUT);
    avr_irq_register_notify(u2, &Impl::on_uart2_out, this);
    for (int i = 0; i < 8; ++i) {
      lcd_hooks[i] = {this, i};
      avr_irq_t* pa = avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ('A'), i);  // D22 + i
      if (pa == nullptr) throw std::runtime_error("bbx-rig: simavr port A not found");
      avr_irq_register_notify(pa, &Impl::on_lcd_pin, &lcd_hooks[i]);
    }
    for (int i = 0; i < 4; ++i) {
      led_hooks[i] = {this, i};
      avr_irq_t* pc = avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ('C'), i);  // D37 - i
      if (pc == nullptr) throw std::runtime_error("bbx-rig: simavr port C not found");
      avr_irq_register_notify(pc, &Impl::on_led_pin, &led_hooks[i]);
    }

    avr_irq_t* twi_out = find_irq(avr, AVR_IOCTL_TWI_GETIRQ('0'), AVR_IOCTL_TWI_GETIRQ(0), TWI_IRQ_OUTPUT);
    twi_in = find_irq(avr, AVR_IOCTL_TWI_GETIRQ('0'), AVR_IOCTL_TWI_GETIRQ(0), TWI_IRQ_INPUT);
    if (twi_out == nullptr || twi_in == nullptr) throw std::runtime_error("bbx-rig: simavr TWI not found");
    avr_irq_register_notify(twi_out, &Impl::on_twi, this);

    avr_irq_t* spi_out = find_irq(avr, AVR_IOCTL_SPI_GETIRQ('0'), AVR_IOCTL_SPI_GETIRQ(0), SPI_IRQ_OUTPUT);
    spi_in = find_irq(avr, AVR_IOCTL_SPI_GETIRQ('0'), AVR_IOCTL_SPI_GETIRQ(0), SPI_IRQ_INPUT);
    if (spi_out == nullptr || spi_in == nullptr) throw std::runtime_error("bbx-rig: simavr SPI not found");
    avr_irq_register_notify(spi_out, &Impl::on_spi, this);

    avr_irq_t* cs0 = avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ('L'), 0);  // D49
    avr_irq_t* cs1 = avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ('L'), 1);  // D48
    int_pin = avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ('E'), 4);         // D2
    adc0 = avr_io_getirq(avr, AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_ADC0);          // A0
    pps_pin = avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ('E'), 5);         // D3: GPS PPS
    if (cs0 == nullptr || cs1 == nullptr || int_pin == nullptr || adc0 == nullptr || pps_pin == nullptr)
      throw std::runtime_error("bbx-rig: simavr port L/E or ADC not found");
    avr_irq_register_notify(cs0, &Impl::on_cs0, this);
    avr_irq_register_notify(cs1, &Impl::on_cs1, this);
    // The MPU INT idles low; strict level triggering would re-fire INT4 on every instruction
    // if the firmware ever selected the low-level mode.
    avr_extint_set_strict_lvl_trig(avr, int_pin_extint, 0);
    avr_raise_irq(int_pin, 0);
    avr_extint_set_strict_lvl_trig(avr, pps_pin_extint, 0);
    avr_raise_irq(pps_pin, 0);  // PPS idles low
    avr_raise_irq(adc0, 5000);  // no key pressed
  }
};

Board::Board(const BoardConfig& config, SensorSignals& signals)
    : impl_(std::make_unique<Impl>(config, signals)) {}

Board::~Board() = default;

void Board::load_elf(const std::string& path) { impl_->load(path); }

void Board::queue_uart_input(int uart, double t_s, std::string bytes, double baud) {
  if (uart != 0 && uart != 2 && uart != 3)
    throw std::invalid_argument("bbx-rig: only UART0, UART2 and UART3 take input");
  if (!(baud > 0.0)) throw std::invalid_argument("bbx-rig: UART baud must be positive");
  impl_->stimuli.push_back({t_s, uart, std::move(bytes), baud, 0});
}

void Board::queue_keypad_mv(double t_s, int millivolts) {
  impl_->stimuli.push_back({t_s, -1, {}, 0.0, millivolts});
}

void Board::queue_pps_level(double t_s, bool high) {
  impl_->stimuli.push_back({t_s, -2, {}, 0.0, high ? 1 : 0});
}

RunResult Board::run(const StopCondition& stop) {
  Impl& s = *impl_;
  if (s.avr == nullptr) throw std::logic_error("bbx-rig: run() before load_elf()");
  s.marker = stop.marker_line;
  s.duty_begin = stop.duty_begin_prefix;
  s.duty_end = stop.duty_end_prefix;
  s.duty_active = s.duty_begin.empty();
  std::stable_sort(s.stimuli.begin() + static_cast<std::ptrdiff_t>(s.next_stimulus), s.stimuli.end(),
                   [](const Impl::Stimulus& a, const Impl::Stimulus& b) { return a.t_s < b.t_s; });
  s.arm_stimulus();
  s.reschedule_devices();
  const auto limit = static_cast<avr_cycle_count_t>(stop.time_limit_s * static_cast<double>(s.avr->frequency));
  const auto wall0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  if (s.duty_active) {
    s.duty_wall0 = wall0;
    s.duty_cpu0 = cpu0;
  }
  RunResult r;
  for (;;) {
    const int state = avr_run(s.avr);
    if (state == cpu_Done) { r.reason = StopReason::firmware_done; break; }
    if (state == cpu_Crashed) { r.reason = StopReason::firmware_crashed; break; }
    if (s.marker_hit) { r.reason = StopReason::marker; break; }
    if (s.avr->cycle >= limit) { r.reason = StopReason::time_limit; break; }
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  r.cpu_s = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  r.cycles = s.avr->cycle;
  r.sleep_cycles = s.sleep_cycles;
  r.simulated_s = s.now_s();
  DutyStats& d = r.duty;
  if (s.duty_active) s.stop_duty();
  d.window_s = s.cycles_to_us(s.duty_stop_cycle - s.duty_start_cycle) * 1e-6;
  d.awake_s = s.cycles_to_us(s.duty_stop_awake - s.duty_start_awake) * 1e-6;
  d.window_wall_s = std::chrono::duration<double>(s.duty_wall1 - s.duty_wall0).count();
  d.window_cpu_s = static_cast<double>(s.duty_cpu1 - s.duty_cpu0) / CLOCKS_PER_SEC;
  d.windows = s.window_awake.size();
  if (d.windows > 0) {
    double sum = 0.0;
    for (double w : s.window_awake) sum += w;
    d.mean_awake = sum / static_cast<double>(d.windows);
    const auto worst = std::max_element(s.window_awake.begin(), s.window_awake.end());
    d.max_awake = *worst;
    d.max_awake_window = static_cast<std::uint64_t>(worst - s.window_awake.begin());
    d.p99_awake = percentile(s.window_awake, 0.99);
    d.periods = s.window_awake;
    std::vector<std::pair<std::uint64_t, double>> all;
    all.reserve(s.window_awake.size());
    for (std::size_t i = 0; i < s.window_awake.size(); ++i) all.emplace_back(i, s.window_awake[i]);
    const std::size_t n = std::min<std::size_t>(10, all.size());
    std::partial_sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(n), all.end(),
                      [](const auto& a, const auto& b) { return a.second > b.second; });
    d.worst.assign(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(n));
  }
  d.services = s.service_us.size();
  if (d.services > 0) {
    double sum = 0.0;
    for (double v : s.service_us) sum += v;
    d.mean_service_us = sum / static_cast<double>(d.services);
    d.max_service_us = *std::max_element(s.service_us.begin(), s.service_us.end());
  }
  if (!s.ack_us.empty()) {
    double sum = 0.0;
    for (double v : s.ack_us) sum += v;
    d.mean_ack_us = sum / static_cast<double>(s.ack_us.size());
    d.max_ack_us = *std::max_element(s.ack_us.begin(), s.ack_us.end());
  }
  s.marker_hit = false;
  s.lcd.finish(r.simulated_s);
  return r;
}

const std::string& Board::uart0_output() const { return impl_->uart0_out; }
const std::string& Board::uart2_output() const { return impl_->uart2_out; }
const Hd44780& Board::lcd() const { return impl_->lcd; }
const std::vector<LedEvent>& Board::led_log() const { return impl_->leds; }

BoardCounters Board::counters() const {
  const Impl& s = *impl_;
  BoardCounters c = s.count;
  const I2cStats& i2c = s.bus.stats();
  c.i2c_starts = i2c.starts;
  c.i2c_address_nacks = i2c.address_nacks;
  c.i2c_bytes_written = i2c.bytes_written;
  c.i2c_bytes_read = i2c.bytes_read;
  c.mpu_samples = s.mpu.samples_latched();
  c.mpu_int_status_reads = s.mpu.int_status_reads();
  c.mag_measurements = s.ak.measurements();
  c.mag_overruns = s.ak.overruns();
  c.eeprom_write_cycles = s.ee0.write_cycles() + s.ee1.write_cycles();
  c.eeprom_busy_nacks = s.ee0.busy_nacks() + s.ee1.busy_nacks();
  c.sram_protocol_errors = s.sram0.protocol_errors() + s.sram1.protocol_errors();
  c.uart0_rx_bytes = s.feed[0].delivered;
  c.uart3_rx_bytes = s.feed[3].delivered;
  c.uart2_rx_bytes = s.feed[2].delivered;
  return c;
}

const std::vector<std::uint8_t>& Board::sram(int chip) const {
  return chip == 0 ? impl_->sram0.memory() : impl_->sram1.memory();
}
const std::vector<std::uint8_t>& Board::eeprom(int chip) const {
  return chip == 0 ? impl_->ee0.memory() : impl_->ee1.memory();
}

const char* to_string(StopReason r) {
  switch (r) {
    case StopReason::marker: return "marker";
    case StopReason::time_limit: return "time_limit";
    case StopReason::firmware_done: return "firmware_done";
    case StopReason::firmware_crashed: return "firmware_crashed";
  }
  return "unknown";
}

}  // namespace bbx::rig
