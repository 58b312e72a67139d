# bbx-fuse: front end of the fuse driver in libs/fusion (docs/fusion.md).
add_executable(bbx-fuse main.cpp)
target_link_libraries(bbx-fuse PRIVATE bbx::fusion bbx::io bbx::app_common CLI11::CLI11)
bbx_target_warnings(bbx-fuse)
