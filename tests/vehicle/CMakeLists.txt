# bbx::vehicle tests (ctest label `vehicle`): mounting estimate against simulated truth.
add_executable(bbx_vehicle_tests mounting_test.cpp)
target_link_libraries(bbx_vehicle_tests PRIVATE bbx::vehicle bbx::sim GTest::gtest_main)
bbx_target_warnings(bbx_vehicle_tests)
gtest_discover_tests(bbx_vehicle_tests PROPERTIES LABELS vehicle DISCOVERY_TIMEOUT 60)
