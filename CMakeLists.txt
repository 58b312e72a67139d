cmake_minimum_required(VERSION 3.25)
project(bbx VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Open car black-box (EDR) forensic toolchain")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BBX_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(BBX_BUILD_TESTS "Build the GoogleTest suite" ON)
option(BBX_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(BBX_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(BBX_BUILD_RIG "Build the simavr firmware rig (needs libsimavr-dev)" ON)

include(cmake/BbxWarnings.cmake)
include(cmake/BbxVersion.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(Ceres REQUIRED)
find_package(Threads REQUIRED)

if(BBX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Libraries (data flows one way: parse -> calib / fusion; sim feeds tests and the rig; platform and
# imu are the floor below them all).
add_subdirectory(libs/platform)
add_subdirectory(libs/imu)
add_subdirectory(libs/parse)
add_subdirectory(libs/io)
add_subdirectory(libs/sim)
add_subdirectory(libs/calib)
add_subdirectory(libs/fusion)
add_subdirectory(libs/vehicle)
add_subdirectory(libs/event)
add_subdirectory(libs/nav)
add_subdirectory(libs/report)

add_subdirectory(apps)

if(BBX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BBX_BUILD_BENCH AND NOT BBX_SANITIZE)
  add_subdirectory(bench)
endif()
if(BBX_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
# The firmware rig (GPL-3.0-or-later, links simavr) runs the real AVR firmware; it also carries the
# end-to-end tests (ctest label e2e).
if(BBX_BUILD_RIG)
  add_subdirectory(firmware/sim)
endif()
