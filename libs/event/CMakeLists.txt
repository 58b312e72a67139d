# bbx::event: Part 563 crash-event analysis (pure library, no I/O; docs/bbx-event.md).
add_library(bbx_event
  src/analysis.cpp
  src/capture.cpp
  src/clipping.cpp
  src/event_facts.cpp
  src/nav_speed.cpp
  src/speed_source.cpp
  src/part563.cpp
  src/precrash.cpp
  src/report_json.cpp
  src/report_tables.cpp
  src/series.cpp
  src/utc_map.cpp
)
add_library(bbx::event ALIAS bbx_event)
target_include_directories(bbx_event PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(bbx_event PUBLIC bbx::nav bbx::vehicle bbx::imu bbx::parse Eigen3::Eigen
                                PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
target_compile_features(bbx_event PUBLIC cxx_std_20)
bbx_target_warnings(bbx_event)
