# Hand-written build of the bbx black-box firmware for the Arduino Mega 2560 (ATmega2560, 16 MHz)
# with Debian's gcc-avr / avr-libc and arduino-core-avr 1.8.7. No IDE, no Java, no arduino-mk.
#   make -C firmware            -> build/blackbox.elf, build/blackbox.hex, size report
#   make -C firmware clean
ARDUINO_DIR ?= /usr/share/arduino/hardware/arduino/avr
CORE_DIR    := $(ARDUINO_DIR)/cores/arduino
VARIANT_DIR := $(ARDUINO_DIR)/variants/mega
SPI_DIR     := $(ARDUINO_DIR)/libraries/SPI/src

MCU   := atmega2560
F_CPU := 16000000UL
CC    := avr-gcc
CXX   := avr-g++
AR    := avr-gcc-ar
OBJCOPY := avr-objcopy
SIZE  := avr-size

BUILD := build
SKETCH_DIR := blackbox

DEFS := -mmcu=$(MCU) -DF_CPU=$(F_CPU) -DARDUINO=10807 -DARDUINO_AVR_MEGA2560 -DARDUINO_ARCH_AVR
INCS := -I$(CORE_DIR) -I$(VARIANT_DIR) -I$(SPI_DIR)
OPT  := -Os -g -ffunction-sections -fdata-sections
# The Arduino core is compiled as shipped (warnings off: not our code). gcc-avr 5.4's float.h
# defines DECIMAL_DIG only for C, and WString.cpp needs it in C++.
CFLAGS_CORE   := $(DEFS) $(INCS) $(OPT) -std=gnu11 -w
CXXFLAGS_CORE := $(DEFS) $(INCS) $(OPT) -std=gnu++11 -fno-exceptions -fno-threadsafe-statics -fpermissive -w \
                 -DDECIMAL_DIG=__DECIMAL_DIG__
CXXFLAGS_APP  := $(DEFS) $(INCS) $(OPT) -std=gnu++14 -fno-exceptions -fno-threadsafe-statics \
                 -fno-rtti -Wall -Wextra -Werror -Wno-unused-parameter -fstack-usage
LDFLAGS := -mmcu=$(MCU) -Os -Wl,--gc-sections -Wl,--relax

CORE_C   := $(wildcard $(CORE_DIR)/*.c)
CORE_CPP := $(wildcard $(CORE_DIR)/*.cpp) $(SPI_DIR)/SPI.cpp
CORE_S   := $(wildcard $(CORE_DIR)/*.S)
CORE_OBJ := $(patsubst $(CORE_DIR)/%,$(BUILD)/core/%.o,$(CORE_C) $(CORE_S) $(filter $(CORE_DIR)/%,$(CORE_CPP))) \
            $(BUILD)/core/SPI.cpp.o

APP_SRC := $(SKETCH_DIR)/blackbox.ino $(wildcard $(SKETCH_DIR)/*.cpp)
APP_HDR := $(wildcard $(SKETCH_DIR)/*.h)
APP_OBJ := $(patsubst $(SKETCH_DIR)/%,$(BUILD)/app/%.o,$(APP_SRC))

# ATmega2560 internal SRAM; the stack margin printed below is what is left after .data + .bss.
RAM_BYTES := 8192

.PHONY: all clean size
all: $(BUILD)/blackbox.hex size

$(BUILD)/core/%.c.o: $(CORE_DIR)/%.c | $(BUILD)/core
	$(CC) $(CFLAGS_CORE) -c $< -o $@
$(BUILD)/core/%.cpp.o: $(CORE_DIR)/%.cpp | $(BUILD)/core
	$(CXX) $(CXXFLAGS_CORE) -c $< -o $@
$(BUILD)/core/SPI.cpp.o: $(SPI_DIR)/SPI.cpp | $(BUILD)/core
	$(CXX) $(CXXFLAGS_CORE) -c $< -o $@
$(BUILD)/core/%.S.o: $(CORE_DIR)/%.S | $(BUILD)/core
	$(CC) $(DEFS) $(INCS) -x assembler-with-cpp -c $< -o $@
$(BUILD)/core/libcore.a: $(CORE_OBJ)
	rm -f $@
	$(AR) rcs $@ $^

$(BUILD)/app/blackbox.ino.o: $(SKETCH_DIR)/blackbox.ino $(APP_HDR) | $(BUILD)/app
	$(CXX) $(CXXFLAGS_APP) -x c++ -c $< -o $@
$(BUILD)/app/boot.cpp.o: $(SKETCH_DIR)/boot.cpp | $(BUILD)/app
	$(CXX) $(filter-out -fstack-usage,$(CXXFLAGS_APP)) -c $< -o $@
$(BUILD)/app/%.cpp.o: $(SKETCH_DIR)/%.cpp $(APP_HDR) | $(BUILD)/app
	$(CXX) $(CXXFLAGS_APP) -c $< -o $@

$(BUILD)/blackbox.elf: $(APP_OBJ) $(BUILD)/core/libcore.a
	$(CC) $(LDFLAGS) -o $@ $(APP_OBJ) $(BUILD)/core/libcore.a -lm

$(BUILD)/blackbox.hex: $(BUILD)/blackbox.elf
	$(OBJCOPY) -O ihex -R .eeprom $< $@

size: $(BUILD)/blackbox.elf
	@$(SIZE) -A $< | awk '/^\.text|^\.data|^\.bss/ {print}'
	@$(SIZE) -C --mcu=$(MCU) $< 2>/dev/null | grep -E 'Program|Data' || true
	@set -e; d=$$($(SIZE) -A $< | awk '/^\.data/ {print $$2}'); b=$$($(SIZE) -A $< | awk '/^\.bss/ {print $$2}'); \
	 t=$$($(SIZE) -A $< | awk '/^\.text/ {print $$2}'); \
	 echo "flash: $$((t + d)) of 253952 bytes (256 kB less the 8 kB boot section)"; \
	 echo "RAM static: $$((d + b)) of $(RAM_BYTES) bytes; left for stack: $$(( $(RAM_BYTES) - d - b )) bytes"; \
	 echo "deepest static stack estimate (-fstack-usage, largest frames): see build/stack-usage.txt"; \
	 cat $(BUILD)/app/*.su 2>/dev/null | sort -t'	' -k2 -n -r | head -15 > $(BUILD)/stack-usage.txt

$(BUILD)/core $(BUILD)/app:
	mkdir -p $@

clean:
	rm -rf $(BUILD)
