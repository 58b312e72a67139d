add_executable(bbx_parse_bench parse_bench.cpp)
target_link_libraries(bbx_parse_bench PRIVATE bbx::parse benchmark::benchmark)
bbx_target_warnings(bbx_parse_bench)
