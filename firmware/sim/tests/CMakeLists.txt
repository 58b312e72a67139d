# SPDX-License-Identifier: GPL-3.0-or-later
find_package(GTest REQUIRED)
include(GoogleTest)

# Datasheet behaviour of the virtual chips, without simavr.
add_executable(bbx_rig_device_tests test_i2c_devices.cpp test_sram.cpp test_hd44780.cpp)
target_link_libraries(bbx_rig_device_tests PRIVATE bbx::rig GTest::gtest_main)
bbx_target_warnings(bbx_rig_device_tests)
gtest_discover_tests(bbx_rig_device_tests PROPERTIES LABELS rig)

# The same chips behind simavr, driven by a real Arduino-core program (needs gcc-avr).
if(BBX_AVR_GPP AND BBX_MAKE)
  set(selftest_dir ${CMAKE_CURRENT_BINARY_DIR}/avr)
  add_custom_command(
    OUTPUT ${selftest_dir}/rig_selftest.elf
    COMMAND ${BBX_MAKE} -s -C ${CMAKE_CURRENT_SOURCE_DIR}/avr BUILD=${selftest_dir}
    DEPENDS avr/rig_selftest.cpp avr/Makefile
    COMMENT "avr-g++: rig self-test program"
    VERBATIM)
  add_custom_target(bbx_rig_selftest_elf DEPENDS ${selftest_dir}/rig_selftest.elf)
  add_executable(bbx_rig_selftest_tests test_rig_selftest.cpp)
  add_dependencies(bbx_rig_selftest_tests bbx_rig_selftest_elf)
  target_compile_definitions(bbx_rig_selftest_tests PRIVATE
    BBX_RIG_SELFTEST_ELF="${selftest_dir}/rig_selftest.elf")
  target_link_libraries(bbx_rig_selftest_tests PRIVATE bbx::rig GTest::gtest_main)
  bbx_target_warnings(bbx_rig_selftest_tests)
  # One process: the suite shares a single ~1 s simulation run.
  add_test(NAME rig.selftest COMMAND bbx_rig_selftest_tests)
  set_tests_properties(rig.selftest PROPERTIES LABELS rig)
endif()

# End to end with the real firmware (label e2e): make -C firmware into the build tree.
if(TARGET bbx_firmware_elf AND TARGET bbx::rig_scenario AND TARGET bbx::parse)
  set(fw_dir ${CMAKE_BINARY_DIR}/firmware-avr)
  add_executable(bbx_rig_e2e_tests test_e2e.cpp test_e2e_format2.cpp)
  add_dependencies(bbx_rig_e2e_tests bbx_firmware_elf)
  target_compile_definitions(bbx_rig_e2e_tests PRIVATE
    BBX_FIRMWARE_ELF="${fw_dir}/blackbox.elf"
    BBX_RIG_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    BBX_SOURCE_DIR="${BBX_REPO_DIR}")
  target_link_libraries(bbx_rig_e2e_tests PRIVATE bbx::rig_scenario bbx::parse GTest::gtest_main)
  bbx_target_warnings(bbx_rig_e2e_tests)
  if(TARGET bbx-calib AND TARGET bbx-fuse)
    target_compile_definitions(bbx_rig_e2e_tests PRIVATE
      BBX_CALIB_EXE="$<TARGET_FILE:bbx-calib>" BBX_FUSE_EXE="$<TARGET_FILE:bbx-fuse>")
    add_dependencies(bbx_rig_e2e_tests bbx-calib bbx-fuse)
  endif()
  add_test(NAME e2e.rig_short_crash COMMAND bbx_rig_e2e_tests)
  set_tests_properties(e2e.rig_short_crash PROPERTIES LABELS e2e)
  # Front panel (issue 16): LCD menus by keypad, Bluetooth console and dump, test modes.
  add_executable(bbx_rig_front_panel_tests test_front_panel.cpp)
  add_dependencies(bbx_rig_front_panel_tests bbx_firmware_elf)
  target_compile_definitions(bbx_rig_front_panel_tests PRIVATE
    BBX_FIRMWARE_ELF="${fw_dir}/blackbox.elf" BBX_RIG_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(bbx_rig_front_panel_tests PRIVATE bbx::rig_scenario bbx::parse GTest::gtest_main)
  bbx_target_warnings(bbx_rig_front_panel_tests)
  add_test(NAME e2e.rig_front_panel COMMAND bbx_rig_front_panel_tests)
  set_tests_properties(e2e.rig_front_panel PROPERTIES LABELS e2e)
endif()
