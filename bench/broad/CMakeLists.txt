# BROAD benchmark harness (bench/README.md "bench/broad"); needs libmatio (Debian libmatio-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
add_executable(bbx_broad_bench broad_bench.cpp broad_metric.cpp broad_params.cpp broad_trial.cpp)
target_link_libraries(bbx_broad_bench PRIVATE bbx::fusion PkgConfig::MATIO fmt::fmt)
bbx_target_warnings(bbx_broad_bench)
