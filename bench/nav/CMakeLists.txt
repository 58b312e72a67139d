# bbx::nav benchmark (bench/README.md, "nav"): navigate() on 12,720 simulated samples.
add_executable(bbx_nav_bench nav_bench.cpp ${CMAKE_SOURCE_DIR}/tests/nav/sim_drive.cpp)
target_link_libraries(bbx_nav_bench PRIVATE bbx::nav bbx::sim bbx::calib bbx::fusion fmt::fmt benchmark::benchmark)
target_compile_definitions(bbx_nav_bench PRIVATE BBX_TESTDATA_DIR="${CMAKE_SOURCE_DIR}/testdata")
bbx_target_warnings(bbx_nav_bench)
# The forward and smoother stages are timed separately through the library's internal header.
target_include_directories(bbx_nav_bench PRIVATE ${CMAKE_SOURCE_DIR}/libs/nav/src)
