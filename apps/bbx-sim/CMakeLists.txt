add_executable(bbx-sim main.cpp)
target_link_libraries(bbx-sim PRIVATE bbx::sim bbx::io bbx::app_common CLI11::CLI11 fmt::fmt)
bbx_target_warnings(bbx-sim)
