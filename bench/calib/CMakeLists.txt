# Google Benchmark programs for libs/calib (numbers in bench/README.md, section "calib").
add_executable(bbx_calib_bench calib_bench.cpp)
target_link_libraries(bbx_calib_bench PRIVATE bbx::calib benchmark::benchmark)
bbx_target_warnings(bbx_calib_bench)
