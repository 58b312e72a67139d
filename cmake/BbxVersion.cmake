# Generates <bbx/version.hpp> with the project version and the git hash of the source tree,
# recorded in every JSON output for provenance.
find_package(Git QUIET)
set(BBX_GIT_HASH "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
                  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                  OUTPUT_VARIABLE BBX_GIT_HASH OUTPUT_STRIP_TRAILING_WHITESPACE
                  ERROR_QUIET RESULT_VARIABLE bbx_git_rc)
  if(NOT bbx_git_rc EQUAL 0)
    set(BBX_GIT_HASH "unknown")
  endif()
endif()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/cmake/version.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/bbx/version.hpp @ONLY)
add_library(bbx_version INTERFACE)
add_library(bbx::version ALIAS bbx_version)
target_include_directories(bbx_version INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/generated)
