# bbx::nav tests (ctest label `nav`): WGS84 / IGRF-13 against published values, the navigator
# against the simulator's truth (libs/sim).
add_executable(bbx_nav_tests geodesy_test.cpp eskf_test.cpp)
target_link_libraries(bbx_nav_tests PRIVATE bbx::nav GTest::gtest_main)
target_include_directories(bbx_nav_tests PRIVATE ${CMAKE_SOURCE_DIR}/libs/nav/src)  # eskf_test: internal pieces
bbx_target_warnings(bbx_nav_tests)
gtest_discover_tests(bbx_nav_tests PROPERTIES LABELS nav DISCOVERY_TIMEOUT 60)

# Against the simulator's truth (needs libs/sim, libs/calib for the calibration, libs/fusion for
# Madgwick's figures beside).
add_executable(bbx_nav_sim_tests sim_drive.cpp drives_test.cpp noise_adapt_test.cpp crash_dumps_test.cpp rig_dumps_test.cpp prior_draw.cpp consistency_test.cpp smooth_drive_test.cpp)
target_link_libraries(bbx_nav_sim_tests PRIVATE bbx::nav bbx::sim bbx::calib bbx::fusion fmt::fmt GTest::gtest_main)
target_compile_definitions(bbx_nav_sim_tests PRIVATE BBX_TESTDATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../testdata")
bbx_target_warnings(bbx_nav_sim_tests)
gtest_discover_tests(bbx_nav_sim_tests TEST_FILTER -NavSlow* PROPERTIES LABELS nav DISCOVERY_TIMEOUT 60)
# Monte-Carlo over drives drawn from the priors (consistency_test.cpp, about 12 s): label montecarlo (ctest -L takes a regex: a name with "nav" in it would run with -L nav).
gtest_discover_tests(bbx_nav_sim_tests TEST_FILTER NavSlow* TEST_SUFFIX .slow PROPERTIES LABELS montecarlo DISCOVERY_TIMEOUT 60)
