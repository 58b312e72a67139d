# Tests of libs/imu (label: imu): decode against datasheet arithmetic, and the same raw records
# through the parser, the simulator's dump path and the calibration CSV reader.
add_executable(bbx_imu_tests decode_test.cpp three_paths_test.cpp)
target_link_libraries(bbx_imu_tests PRIVATE bbx::imu bbx::parse bbx::sim bbx::calib fmt::fmt
                                            GTest::gtest GTest::gtest_main)
bbx_target_warnings(bbx_imu_tests)
gtest_discover_tests(bbx_imu_tests PROPERTIES LABELS imu DISCOVERY_TIMEOUT 60)
