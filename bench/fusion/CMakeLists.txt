# bbx::fusion benchmarks (bench/README.md, "fusion").
add_executable(bbx_fusion_bench madgwick_bench.cpp format_bench.cpp)
target_link_libraries(bbx_fusion_bench PRIVATE bbx::fusion benchmark::benchmark)
bbx_target_warnings(bbx_fusion_bench)

# Input generator for timing bbx-fuse end to end on 1 million samples.
add_executable(bbx_fusion_make_input make_fuse_input.cpp)
target_link_libraries(bbx_fusion_make_input PRIVATE fmt::fmt)
bbx_target_warnings(bbx_fusion_make_input)
