# bbx_target_warnings(<target>): the project's warning set, as errors, on one target.
function(bbx_target_warnings target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
      -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual -Werror>
    $<$<COMPILE_LANGUAGE:C>:-Wall -Wextra -Werror>)
  # GCC's -Wmaybe-uninitialized is unreliable under the sanitizers' instrumentation (false reports
  # inside std::optional and libstdc++'s <regex> at -O1/-O2); the release build keeps it as an
  # error, and the sanitizers themselves catch real uninitialised reads.
  if(BBX_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
endfunction()
