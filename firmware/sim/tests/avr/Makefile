# SPDX-License-Identifier: GPL-3.0-or-later
# AVR program that exercises every virtual device of the rig through the Arduino core (Wire, SPI,
# HardwareSerial, analogRead, attachInterrupt), so the rig test can check them per datasheet.
#   make -C firmware/sim/tests/avr BUILD=<dir>   -> <dir>/rig_selftest.elf
ARDUINO_DIR ?= /usr/share/arduino/hardware/arduino/avr
CORE := $(ARDUINO_DIR)/cores/arduino
WIRE := $(ARDUINO_DIR)/libraries/Wire/src
SPI  := $(ARDUINO_DIR)/libraries/SPI/src
BUILD ?= build

DEFS := -mmcu=atmega2560 -DF_CPU=16000000UL -DARDUINO=10807 -DARDUINO_AVR_MEGA2560 -DARDUINO_ARCH_AVR
INCS := -I$(CORE) -I$(ARDUINO_DIR)/variants/mega -I$(WIRE) -I$(WIRE)/utility -I$(SPI)
OPT  := -Os -ffunction-sections -fdata-sections
CFLAGS   := $(DEFS) $(INCS) $(OPT) -std=gnu11 -w
# gcc-avr 5.4's float.h defines DECIMAL_DIG for C99 only; WString.cpp needs it in C++ too.
CXXFLAGS := $(DEFS) $(INCS) $(OPT) -std=gnu++11 -fno-exceptions -fno-threadsafe-statics -fpermissive -w \
            -DDECIMAL_DIG=__DECIMAL_DIG__

CORE_SRC := $(wildcard $(CORE)/*.c) $(wildcard $(CORE)/*.cpp) $(CORE)/wiring_pulse.S \
            $(WIRE)/Wire.cpp $(WIRE)/utility/twi.c $(SPI)/SPI.cpp
CORE_OBJ := $(addprefix $(BUILD)/core/,$(addsuffix .o,$(notdir $(CORE_SRC))))
vpath %.c $(CORE) $(WIRE)/utility
vpath %.cpp $(CORE) $(WIRE) $(SPI)
vpath %.S $(CORE)

$(BUILD)/rig_selftest.elf: $(BUILD)/rig_selftest.o $(CORE_OBJ)
	avr-gcc -mmcu=atmega2560 -Os -Wl,--gc-sections -o $@ $^ -lm
$(BUILD)/rig_selftest.o: rig_selftest.cpp | $(BUILD)/core
	avr-g++ $(DEFS) $(INCS) $(OPT) -std=gnu++11 -fno-exceptions -fno-threadsafe-statics -Wall -Wextra -Werror -c $< -o $@
$(BUILD)/core/%.c.o: %.c | $(BUILD)/core
	avr-gcc $(CFLAGS) -c $< -o $@
$(BUILD)/core/%.cpp.o: %.cpp | $(BUILD)/core
	avr-g++ $(CXXFLAGS) -c $< -o $@
$(BUILD)/core/%.S.o: %.S | $(BUILD)/core
	avr-gcc $(DEFS) $(INCS) -x assembler-with-cpp -c $< -o $@
$(BUILD)/core:
	mkdir -p $@
