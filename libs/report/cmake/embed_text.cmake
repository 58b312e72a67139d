# cmake -P embed_text.cmake: writes OUT, a C++ source defining `NAME` (a std::string_view in
# namespace bbx::report::scripts) that holds the bytes of IN, as raw string literals of at most
# 16 kB each (one literal per chunk keeps every compiler within its literal limits).
file(READ "${IN}" text)
set(delim "bbx_js_")
string(FIND "${text}" ")${delim}\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${IN} contains the raw-string delimiter )${delim}\"")
endif()
string(LENGTH "${text}" n)
set(body "")
set(pos 0)
while(pos LESS n)
  string(SUBSTRING "${text}" ${pos} 16384 chunk)
  string(APPEND body "R\"${delim}(${chunk})${delim}\"\n")
  math(EXPR pos "${pos} + 16384")
endwhile()
file(WRITE "${OUT}.tmp" "// Generated from ${IN} by libs/report/cmake/embed_text.cmake; do not edit.\n#include <string_view>\nnamespace bbx::report::scripts {\nextern const std::string_view ${NAME};\nconst std::string_view ${NAME} =\n${body};\n}  // namespace bbx::report::scripts\n")
file(RENAME "${OUT}.tmp" "${OUT}")
