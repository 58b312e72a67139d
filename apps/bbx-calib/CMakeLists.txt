# bbx-calib: CLI front end of libs/calib (self-tests, calibration fits, apply, check).
add_executable(bbx-calib main.cpp report.cpp inputs.cpp)
target_link_libraries(bbx-calib PRIVATE bbx::calib bbx::parse bbx::version CLI11::CLI11 fmt::fmt
                                        nlohmann_json::nlohmann_json)
bbx_target_warnings(bbx-calib)
