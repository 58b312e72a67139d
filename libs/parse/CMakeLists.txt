# bbx_parse: verify and decode black-box serial dumps (docs/dump-format.md), write bbx-parse outputs.
add_library(bbx_parse
  src/crc16.cpp
  src/diagnostic.cpp
  src/dump_parser.cpp
  src/format2.cpp
  src/dump_writer.cpp
  src/export.cpp
  src/gps_decode.cpp
  src/grammar.cpp
  src/read_file.cpp
  src/records.cpp
  src/ring.cpp
  src/sha256.cpp
)
add_library(bbx::parse ALIAS bbx_parse)
target_include_directories(bbx_parse PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(bbx_parse PUBLIC cxx_std_20)
target_link_libraries(bbx_parse
  PUBLIC bbx::imu Eigen3::Eigen  # imported target: its headers are SYSTEM includes
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json OpenSSL::Crypto bbx::version)
bbx_target_warnings(bbx_parse)
