# bbx::nav: GNSS-aided inertial navigation (error-state Kalman filter + RTS smoother), WGS84 and
# IGRF-13 (docs/nav.md). The coefficient table is embedded from data/ at build time.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/data/igrf13_2015_2025.txt BBX_IGRF_TEXT)
configure_file(src/igrf13_text.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/igrf13_text.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS data/igrf13_2015_2025.txt)
add_library(bbx_nav
  src/dump_input.cpp
  src/eskf.cpp
  src/forward.cpp
  src/geomagnetic.cpp
  src/gps_fix.cpp
  src/imu_delay.cpp
  src/heading_carry_back.cpp
  src/init.cpp
  src/measurements.cpp
  src/nav_output.cpp
  src/navigate.cpp
  src/noise_adapt.cpp
  src/params.cpp
  src/query.cpp
  src/recorded_gravity.cpp
  src/sensor_time_noise.cpp
  src/setup.cpp
  src/smoother.cpp
  src/wgs84.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/igrf13_text.cpp
)
add_library(bbx::nav ALIAS bbx_nav)
target_include_directories(bbx_nav PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                   PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(bbx_nav PUBLIC cxx_std_20)
target_link_libraries(bbx_nav PUBLIC bbx::parse Eigen3::Eigen PUBLIC nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
bbx_target_warnings(bbx_nav)
