# SPDX-License-Identifier: GPL-3.0-or-later
# bbx-rig: the real firmware ELF on simavr with virtual sensors and memories. This folder is
# GPL-3.0-or-later because it links simavr (GPL-3); see LICENSE. Nothing outside links it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SIMAVR REQUIRED IMPORTED_TARGET simavr)
find_library(BBX_LIBELF elf REQUIRED)  # simavr.pc lists libelf only as Requires.private

add_library(bbx_rig STATIC
  src/ak8963.cpp
  src/board.cpp
  src/eeprom_24aa1025.cpp
  src/hd44780.cpp
  src/i2c_bus.cpp
  src/keypad.cpp
  src/mpu9250.cpp
  src/sram_23lc1024.cpp)
add_library(bbx::rig ALIAS bbx_rig)
target_include_directories(bbx_rig PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bbx_rig PRIVATE PkgConfig::SIMAVR ${BBX_LIBELF})
target_compile_features(bbx_rig PUBLIC cxx_std_20)
bbx_target_warnings(bbx_rig)

# The scenario front end needs libs/sim (signals, NMEA, scripted events).
if(TARGET bbx::sim)
  add_library(bbx_rig_scenario STATIC src/scenario_signals.cpp src/rig_run.cpp src/cli_specs.cpp)
  add_library(bbx::rig_scenario ALIAS bbx_rig_scenario)
  target_link_libraries(bbx_rig_scenario PUBLIC bbx::rig bbx::sim PRIVATE nlohmann_json::nlohmann_json)
  bbx_target_warnings(bbx_rig_scenario)
  add_executable(bbx-rig app/main.cpp)
  target_link_libraries(bbx-rig PRIVATE bbx::rig_scenario CLI11::CLI11 fmt::fmt)
  bbx_target_warnings(bbx-rig)
endif()

cmake_path(GET CMAKE_CURRENT_SOURCE_DIR PARENT_PATH _fw_dir)
cmake_path(GET _fw_dir PARENT_PATH BBX_REPO_DIR)

# The real firmware, built by its own Makefile into the build tree (make is incremental).
find_program(BBX_AVR_GPP avr-g++)
find_program(BBX_MAKE make)
if(BBX_AVR_GPP AND BBX_MAKE)
  add_custom_target(bbx_firmware_elf
    COMMAND ${BBX_MAKE} -s -C ${_fw_dir} BUILD=${CMAKE_BINARY_DIR}/firmware-avr
    BYPRODUCTS ${CMAKE_BINARY_DIR}/firmware-avr/blackbox.elf
    COMMENT "make -C firmware (blackbox.elf)"
    VERBATIM)
endif()

if(BBX_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# testdata/rig/ regeneration (one command; see regen-testdata.sh). Needs bbx-sim and avr-gcc.
if(TARGET bbx-rig AND TARGET bbx-sim AND TARGET bbx_firmware_elf)
  add_custom_target(rig-testdata
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regen-testdata.sh $<TARGET_FILE:bbx-rig> $<TARGET_FILE:bbx-sim>
            ${CMAKE_BINARY_DIR}/firmware-avr/blackbox.elf ${BBX_REPO_DIR}
    DEPENDS bbx-rig bbx-sim bbx_firmware_elf
    COMMENT "Regenerating testdata/rig/ from the bundled scenarios"
    VERBATIM USES_TERMINAL)
endif()
