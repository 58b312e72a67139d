#include "ui.h"

#include "defs.h"
#include "events.h"
#include "gps.h"
#include "lcd.h"

namespace ui {

namespace {

// Menu labels (thesis Fig. 3.5 for the tests; Defs.h OPERA_* and README for the operations).
const char kOp1[] PROGMEM = "Coleta de dados";
const char kOp2[] PROGMEM = "Dump EEPROM";
const char kOp3[] PROGMEM = "Dump SRAM";
const char kFree[] PROGMEM = "(livre)";
const char kOp5[] PROGMEM = "Calib. de fabrica";
const char kOp6[] PROGMEM = "Captura mag.";
const char kOp8[] PROGMEM = "Captura acel.";
const char* const kOpNames[kOperationModes] PROGMEM = {kOp1, kOp2, kOp3, kFree, kOp5, kOp6, kOp6, kOp8, kFree};
const char kT1[] PROGMEM = "LEDs";
const char kT2[] PROGMEM = "LCD";
const char kT3[] PROGMEM = "Teclado";
const char kT4[] PROGMEM = "TWI (I2C)";
const char kT5[] PROGMEM = "Acel e giro";
const char kT6[] PROGMEM = "Magnetometro";
const char kT7[] PROGMEM = "SRAM";
const char kT8[] PROGMEM = "EEPROM 24AA1025";
const char kT9[] PROGMEM = "GPS: Tudo";
const char kT10[] PROGMEM = "GPS: Interpreta";
const char kT11[] PROGMEM = "GPS: U-Center";
const char kT12[] PROGMEM = "MPU-->MatLab";
const char kT13[] PROGMEM = "Blue Tooth";
const char kT14[] PROGMEM = "BT - Cmds AT";
const char kT15[] PROGMEM = "Self test mpu";
const char kT16[] PROGMEM = "Self test mag";
const char kT17[] PROGMEM = "Estado";
const char* const kTestNames[kTestModes] PROGMEM = {kT1,  kT2,  kT3,  kT4,  kT5,  kT6,  kT7,  kT8, kT9,
                                                    kT10, kT11, kT12, kT13, kT14, kT15, kT16, kT17};

const __FlashStringHelper* name(bool operation, int8_t n) {
  const int8_t count = operation ? kOperationModes : kTestModes;
  if (n < 1 || n > count) return F("?");
  const char* const* table = operation ? kOpNames : kTestNames;
  return reinterpret_cast<const __FlashStringHelper*>(pgm_read_ptr(&table[n - 1]));
}

// "<arrow or space><n>-<name>" on one row.
void item(uint8_t row, bool operation, int8_t n, bool selected) {
  lcd::line(row, F(""));
  lcd::put(row, 0, selected ? lcd::kArrowRight : ' ');
  uint8_t col = 1;
  if (n >= 10) lcd::put(row, col++, char('0' + n / 10));
  lcd::put(row, col++, char('0' + n % 10));
  lcd::put(row, col++, '-');
  lcd::text(row, col, name(operation, n));
}

uint8_t g_job = 0;      // status_tick: next field to refresh
uint8_t g_wait = 0;     // periods until the next field

}  // namespace

void line(uint8_t row, const __FlashStringHelper* s) { lcd::line(row, s ? s : F("")); }

void lines(const __FlashStringHelper* l0, const __FlashStringHelper* l1, const __FlashStringHelper* l2,
           const __FlashStringHelper* l3) {
  line(0, l0);
  line(1, l1);
  line(2, l2);
  line(3, l3);
}

void menu(bool operation, int8_t selected) {
  line(0, operation ? F("== Modo Operacao ==") : F("=== Modo Teste ==="));
  const int8_t count = operation ? kOperationModes : kTestModes;
  item(1, operation, selected, true);
  item(2, operation, int8_t(selected % count + 1), false);
  lcd::line(3, F("  :menu centro:roda"));
  lcd::put(3, 0, lcd::kArrowLeft);
  lcd::put(3, 1, lcd::kArrowRight);
}

void running(bool operation, int8_t n) {
  lcd::line(0, F(""));
  lcd::put(0, 0, operation ? 'o' : 't');
  uint8_t col = 1;
  if (n >= 10) lcd::put(0, col++, char('0' + (n / 10) % 10));
  lcd::put(0, col++, char('0' + n % 10));
  lcd::text(0, uint8_t(col + 1), name(operation, n));
  line(1, F("em execucao"));
  line(2, nullptr);
  line(3, nullptr);
}

void status_begin() {
  lines(F("o1 GRAVANDO  GPS:--"), F("Amostras:"), F("Livre:"), F("Gatilho: nao"));
  g_job = 0;
  g_wait = 0;
}

void status_tick(const OpRecord& op, uint32_t written, bool triggered, const char* samples_ascii) {
  // One field per call, 10 calls apart (calls come in 4 of 10 samples): each field refreshes
  // about once a second and no sample pays for more than one (the costliest, memory left, is
  // five 16-bit divisions).
  if (g_wait) {
    --g_wait;
    return;
  }
  g_wait = 9;
  switch (g_job) {
    case 0: lcd::text(1, 13, samples_ascii); break;
    case 1:
      if (written >= kMpuRecords) {
        lcd::text(2, 7, F("  0.0 s anel"));  // ring mode: the oldest samples are overwritten
      } else {
        const uint16_t tenths = uint16_t((kMpuRecords - written) / 10);  // samples are 10 ms
        lcd::number16(2, 7, uint16_t(tenths / 10), 5);
        lcd::put(2, 12, '.');
        lcd::put(2, 13, char('0' + tenths % 10));
        lcd::text(2, 14, F(" s    "));
      }
      break;
    case 2: {
      const char f = gps::fix_char();
      lcd::text(0, 17, f == '2' ? F("2D") : f == '3' ? F("3D") : f == 'A' ? F("ok") : f == '-' ? F("--") : F("V "));
      break;
    }
    default:
      lcd::text(3, 9, triggered ? F("SIM!") : F("nao "));
      break;
  }
  g_job = uint8_t((g_job + 1) & 3);
}

void result(const OpRecord& op) {
  static const char* const kWhy[] = {"FIM", "FIM: colisao", "FIM: usuario", "FIM: memoria", "FIM: IMU perdida"};
  lcd::line(0, F("o1 "));
  lcd::text(0, 3, kWhy[op.stop_reason < 5 ? op.stop_reason : 0]);
  if (op.crashed != kCodeYes) {
    line(1, F("Sem evento"));
  } else if (op.event_slot == 0xFF) {
    line(1, F("Evento NAO gravado"));
  } else {
    lcd::line(1, F("Evento "));
    lcd::number(1, 7, op.event_number, 1);
    uint8_t col = 8;
    for (uint32_t v = op.event_number; v >= 10; v /= 10) ++col;
    lcd::text(1, uint8_t(col + 1), op.lock_reason != events::kNotLocked ? F("TRAVADO") : F("gravado"));
  }
  switch (op.ee_copy) {
    case 1: line(2, F("Copia EEPROM: ok")); break;
    case 2: line(2, F("Copia EEPROM: FALHA")); break;
    case 4: line(2, F("EEPROM: mantida")); break;
    default: line(2, F("Copia EEPROM: nao")); break;
  }
  dump_state(false);
}

void dump_state(bool done) { line(3, done ? F("Dump pronto: o3") : F("Dump: enviando...")); }

void six_point(uint8_t k, uint8_t axis_dir) {
  lcd::line(0, F("o5 Seis pontos  /6"));
  lcd::put(0, 15, char('0' + k));
  lcd::line(1, F("Eixo   para "));
  lcd::put(1, 5, char('X' + axis_dir / 2));
  lcd::text(1, 12, axis_dir % 2 ? F("baixo") : F("cima"));
  line(2, F("Botao: mede"));
  line(3, F("(serial x: aborta)"));
}

void countdown(uint8_t seconds) {
  lcd::line(2, F("inicio em"));
  lcd::number16(2, 10, seconds, 2);
  lcd::text(2, 12, F(" s"));
}

}  // namespace ui
