# bbx-calib: CLI front end of libs/calib (self-tests, calibration fits, apply, check).
add_executable(bbx-calib main.cpp options.cpp)
target_link_libraries(bbx-calib PRIVATE bbx::calib bbx::io bbx::app_common CLI11::CLI11 fmt::fmt)
bbx_target_warnings(bbx-calib)
