# bbx::event tests (ctest label `event`): Part 563 definitions on constructed pulses; the whole
# analysis on the rig dumps against the scenario truth (sim.json, mpu_log.csv).
add_executable(bbx_event_tests part563_test.cpp nav_speed_test.cpp)
target_link_libraries(bbx_event_tests PRIVATE bbx::event GTest::gtest_main)
bbx_target_warnings(bbx_event_tests)
gtest_discover_tests(bbx_event_tests PROPERTIES LABELS event DISCOVERY_TIMEOUT 60)

# Rig acceptance: needs the factory calibration of the bundled unit (bbx-calib, ctest fixture).
if(TARGET bbx::calib AND TARGET bbx-calib)
  add_executable(bbx_event_rig_tests rig_acceptance_test.cpp)
  target_link_libraries(bbx_event_rig_tests PRIVATE bbx::event bbx::calib nlohmann_json::nlohmann_json GTest::gtest_main)
  target_compile_definitions(bbx_event_rig_tests PRIVATE
    BBX_RIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../testdata/rig"
    BBX_EVENT_CALIB="${CMAKE_CURRENT_BINARY_DIR}/factory-calib.json")
  bbx_target_warnings(bbx_event_rig_tests)
  add_test(NAME event.factory_calibration
           COMMAND bbx-calib factory ${CMAKE_CURRENT_SOURCE_DIR}/../../testdata/rig/factory_calibration/dump.txt
                   -o ${CMAKE_CURRENT_BINARY_DIR}/factory-calib.json)
  set_tests_properties(event.factory_calibration PROPERTIES LABELS event FIXTURES_SETUP event_calib)
  gtest_discover_tests(bbx_event_rig_tests PROPERTIES LABELS event FIXTURES_REQUIRED event_calib DISCOVERY_TIMEOUT 60)
endif()
