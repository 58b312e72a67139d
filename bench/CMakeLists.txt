find_package(benchmark REQUIRED)
add_subdirectory(parse)
add_subdirectory(calib)
add_subdirectory(fusion)
