# bbx-fuse: joins bbx::calib (applies calib.json) and bbx::fusion (docs/fusion.md).
add_executable(bbx-fuse
  imu_csv_reader.cpp
  main.cpp
  mapped_file.cpp
)
target_link_libraries(bbx-fuse PRIVATE bbx::fusion bbx::calib bbx::parse bbx::version
                                       CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
bbx_target_warnings(bbx-fuse)
