# tests/support: helpers shared by the test suites (header-only, test code only).
include_directories(${CMAKE_CURRENT_SOURCE_DIR}/support)
find_package(GTest REQUIRED)
include(GoogleTest)
if(BBX_SANITIZE)
  # Under the sanitizers the test code itself is built without optimisation (the libraries and
  # apps keep -O1): measured on a fresh clone, the sanitized build took 112 s less and its ctest
  # 51 s more (CI's budget).
  add_compile_options(-O0)
endif()
add_subdirectory(platform)
add_subdirectory(imu)
add_subdirectory(parse)
add_subdirectory(sim)
add_subdirectory(calib)
add_subdirectory(fusion)
add_subdirectory(vehicle)
add_subdirectory(event)
add_subdirectory(nav)
add_subdirectory(io)
add_subdirectory(equations)
add_subdirectory(tree)
add_subdirectory(report)
