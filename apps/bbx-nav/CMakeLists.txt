# bbx-nav: GPS-aided inertial navigation of a dump (docs/bbx-nav.md).
add_executable(bbx-nav main.cpp)
target_link_libraries(bbx-nav PRIVATE bbx::nav bbx::vehicle bbx::calib bbx::parse bbx::io bbx::app_common
                                      bbx::version CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
bbx_target_warnings(bbx-nav)
