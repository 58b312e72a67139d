add_executable(bbx_event_bench event_bench.cpp)
target_link_libraries(bbx_event_bench PRIVATE bbx::event bbx::calib benchmark::benchmark)
target_compile_definitions(bbx_event_bench PRIVATE
  BBX_BENCH_DUMP="${CMAKE_CURRENT_SOURCE_DIR}/../../testdata/rig/simulation_1/dump.txt")
bbx_target_warnings(bbx_event_bench)
