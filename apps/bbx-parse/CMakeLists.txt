add_executable(bbx-parse main.cpp)
target_link_libraries(bbx-parse PRIVATE bbx::parse bbx::io bbx::app_common CLI11::CLI11 fmt::fmt)
bbx_target_warnings(bbx-parse)
