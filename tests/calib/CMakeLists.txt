# Tests of libs/calib (ctest label `calib`). Exact-math tests on constructed inputs, and
# acceptance tests on libs/sim captures with known device errors (separate executable).
add_executable(bbx_calib_tests
  six_point_test.cpp
  accel_lsq_test.cpp
  gyro_test.cpp
  mag_minmax_lq_test.cpp
  mag_ellipsoid_test.cpp
  self_test_test.cpp
  drift_test.cpp
  calibration_file_test.cpp
  matlab_files_test.cpp
  sample_csv_test.cpp
  dump_inputs_test.cpp
)
target_link_libraries(bbx_calib_tests PRIVATE bbx::calib Ceres::ceres GTest::gtest GTest::gtest_main)
target_compile_definitions(bbx_calib_tests PRIVATE BBX_TESTDATA_DIR="${PROJECT_SOURCE_DIR}/testdata")
target_include_directories(bbx_calib_tests PRIVATE ${PROJECT_SOURCE_DIR}/libs/calib/src)  # cost_functions.hpp
bbx_target_warnings(bbx_calib_tests)
gtest_discover_tests(bbx_calib_tests PROPERTIES LABELS calib DISCOVERY_TIMEOUT 60)

if(TARGET bbx::sim)
  add_executable(bbx_calib_sim_tests sim_acceptance_test.cpp)
  target_link_libraries(bbx_calib_sim_tests PRIVATE bbx::calib bbx::sim GTest::gtest GTest::gtest_main)
  bbx_target_warnings(bbx_calib_sim_tests)
  gtest_discover_tests(bbx_calib_sim_tests PROPERTIES LABELS calib DISCOVERY_TIMEOUT 60)
endif()

if(TARGET bbx-calib)
  add_executable(bbx_calib_cli_tests cli_test.cpp)
  target_link_libraries(bbx_calib_cli_tests PRIVATE bbx::calib nlohmann_json::nlohmann_json GTest::gtest
                                                    GTest::gtest_main)
  target_compile_definitions(bbx_calib_cli_tests PRIVATE BBX_CALIB_EXE="$<TARGET_FILE:bbx-calib>"
                                                         BBX_TESTDATA_DIR="${PROJECT_SOURCE_DIR}/testdata")
  add_dependencies(bbx_calib_cli_tests bbx-calib)
  bbx_target_warnings(bbx_calib_cli_tests)
  gtest_discover_tests(bbx_calib_cli_tests PROPERTIES LABELS calib DISCOVERY_TIMEOUT 60)
endif()
