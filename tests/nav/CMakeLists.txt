# bbx::nav tests (ctest label `nav`): WGS84 / IGRF-13 against published values, the navigator
# against the simulator's truth (libs/sim).
add_executable(bbx_nav_tests geodesy_test.cpp)
target_link_libraries(bbx_nav_tests PRIVATE bbx::nav GTest::gtest_main)
bbx_target_warnings(bbx_nav_tests)
gtest_discover_tests(bbx_nav_tests PROPERTIES LABELS nav DISCOVERY_TIMEOUT 60)
