// Operation 5, factory calibration (thesis 3.4.2 items 1-7, B.4-B.7) into the internal EEPROM
// (FactoryRecord, Defs.h CF_* layout), each byte written with eeprom_update and verified.
#pragma once

namespace factory {
void run();
}
