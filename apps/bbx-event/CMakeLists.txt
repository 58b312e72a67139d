add_executable(bbx-event main.cpp)
target_link_libraries(bbx-event PRIVATE bbx::event bbx::nav bbx::vehicle bbx::calib bbx::parse bbx::io bbx::app_common
                                        bbx::version CLI11::CLI11 fmt::fmt)
bbx_target_warnings(bbx-event)
