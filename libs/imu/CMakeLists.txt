# bbx::imu — the ground floor: sample types, datasheet scale tables, units and the one raw -> SI
# decode of an MPU-9250 + AK8963 record. Header-only; depends on Eigen's Core only.
add_library(bbx_imu INTERFACE)
add_library(bbx::imu ALIAS bbx_imu)
target_include_directories(bbx_imu INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(bbx_imu INTERFACE cxx_std_20)
target_link_libraries(bbx_imu INTERFACE Eigen3::Eigen)
