# libFuzzer targets (BBX_BUILD_FUZZ=ON, CMAKE_CXX_COMPILER=clang++). See fuzz/run.sh.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "BBX_BUILD_FUZZ needs clang (configure with -DCMAKE_CXX_COMPILER=clang++)")
endif()
set(bbx_fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                   -fno-omit-frame-pointer -g)
# Instrument the parser itself for coverage and sanitizers, not only the harness.
target_compile_options(bbx_parse PRIVATE ${bbx_fuzz_flags})

add_executable(bbx_parse_fuzz parse_fuzz.cpp)
target_link_libraries(bbx_parse_fuzz PRIVATE bbx::parse)
target_compile_options(bbx_parse_fuzz PRIVATE -fsanitize=fuzzer,address,undefined
                       -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
target_link_options(bbx_parse_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
bbx_target_warnings(bbx_parse_fuzz)
