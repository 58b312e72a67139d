# bbx::fusion: axis alignment, Madgwick IMU/MARG filter, Euler conversion, e-compass init.
add_library(bbx_fusion
  src/ecompass.cpp
  src/euler.cpp
  src/fixed_format.cpp
  src/fuse.cpp
  src/madgwick.cpp
  src/orientation_csv.cpp
  src/remap.cpp
  src/sample_period.cpp
)
add_library(bbx::fusion ALIAS bbx_fusion)
target_include_directories(bbx_fusion PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bbx_fusion PUBLIC bbx::imu Eigen3::Eigen fmt::fmt)
target_compile_features(bbx_fusion PUBLIC cxx_std_20)
bbx_target_warnings(bbx_fusion)
