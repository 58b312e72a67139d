# bbx-report: the forensic report of a dump (docs/bbx-report.md). Built when libs/report is.
if(TARGET bbx::report)
  add_executable(bbx-report main.cpp pdf_step.cpp)
  target_link_libraries(bbx-report PRIVATE bbx::report bbx::vehicle bbx::io bbx::app_common CLI11::CLI11 fmt::fmt)
  bbx_target_warnings(bbx-report)
endif()
