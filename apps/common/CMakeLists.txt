# bbx_app_common: CLI plumbing shared by every tool (exit codes, --version, stdout check).
add_library(bbx_app_common STATIC cli.cpp)
add_library(bbx::app_common ALIAS bbx_app_common)
target_include_directories(bbx_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bbx_app_common PUBLIC bbx::io CLI11::CLI11 PRIVATE fmt::fmt bbx::version)
bbx_target_warnings(bbx_app_common)
