# bbx::event tests (ctest label `event`): Part 563 definitions on constructed pulses; the whole
# analysis on the rig dumps against the scenario truth (sim.json, mpu_log.csv).
add_executable(bbx_event_tests part563_test.cpp)
target_link_libraries(bbx_event_tests PRIVATE bbx::event GTest::gtest_main)
bbx_target_warnings(bbx_event_tests)
gtest_discover_tests(bbx_event_tests PROPERTIES LABELS event DISCOVERY_TIMEOUT 60)
