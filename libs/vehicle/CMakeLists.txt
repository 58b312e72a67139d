# bbx::vehicle: how the box is mounted in the vehicle (body_from_mpu), used by event and nav.
add_library(bbx_vehicle
  src/gps_forward.cpp
  src/mounting.cpp
  src/rest_down.cpp
)
add_library(bbx::vehicle ALIAS bbx_vehicle)
target_include_directories(bbx_vehicle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(bbx_vehicle PUBLIC bbx::imu bbx::parse Eigen3::Eigen PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
target_compile_features(bbx_vehicle PUBLIC cxx_std_20)
bbx_target_warnings(bbx_vehicle)
