# bbx::calib — self-tests and sensor calibration (thesis 2.1.4, 2.2, 4.1, 4.2, Appendix A).
# Estimation (the *_fit.cpp files) and application (imu_model.cpp) are kept apart: bbx-fuse links
# this library only to apply a calibration file.
add_library(bbx_calib
  src/gate.cpp
  src/static_detector.cpp
  src/gyro_fit.cpp
  src/accel_six_point_fit.cpp
  src/accel_lsq_fit.cpp
  src/mag_minmax_fit.cpp
  src/mag_lq_fit.cpp
  src/mag_ellipsoid_fit.cpp
  src/mag_2d_fit.cpp
  src/mag_quality.cpp
  src/self_test.cpp
  src/drift_check.cpp
  src/calibration_file.cpp
  src/matlab_files.cpp
  src/imu_model.cpp
  src/sample_csv.cpp
  src/dump_inputs.cpp
  src/calibration_validity.cpp
  src/check.cpp
  src/factory_commands.cpp
  src/file_commands.cpp
  src/fit_commands.cpp
  src/report_text.cpp
  src/sample_input.cpp
  src/sample_limits.cpp
)
add_library(bbx::calib ALIAS bbx_calib)
target_include_directories(bbx_calib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bbx_calib
  PUBLIC bbx::imu bbx::parse bbx::io Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE Ceres::ceres fmt::fmt bbx::version)
target_compile_features(bbx_calib PUBLIC cxx_std_20)
bbx_target_warnings(bbx_calib)
