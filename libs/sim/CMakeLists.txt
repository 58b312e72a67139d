# bbx_sim: scenario -> closed-form truth -> MPU-9250 / AK8963 / GPS models (docs/scenarios.md).
add_library(bbx_sim
  src/ak8963_registers.cpp
  src/csv.cpp
  src/device_errors.cpp
  src/dump.cpp
  src/dlpf.cpp
  src/earth.cpp
  src/mag_disturbance.cpp
  src/mpu_registers.cpp
  src/nmea.cpp
  src/scenario.cpp
  src/scenario_builders.cpp
  src/scenario_json.cpp
  src/run_size.cpp
  src/scenario_json_write.cpp
  src/scenario_segments_json.cpp
  src/offline_run.cpp
  src/device_model.cpp
  src/trajectory.cpp
)
add_library(bbx::sim ALIAS bbx_sim)
target_include_directories(bbx_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                   PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(bbx_sim PUBLIC cxx_std_20)
target_link_libraries(bbx_sim
  PUBLIC bbx::imu Eigen3::Eigen
  PRIVATE bbx::parse fmt::fmt nlohmann_json::nlohmann_json)
bbx_target_warnings(bbx_sim)
