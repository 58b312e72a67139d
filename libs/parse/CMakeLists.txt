# bbx_parse: verify and decode black-box serial dumps (docs/dump-format.md), write bbx-parse outputs.
add_library(bbx_parse
  src/crc16.cpp
  src/cross_checks.cpp
  src/damage.cpp
  src/diagnostic.cpp
  src/dump_writer.cpp
  src/event_records.cpp
  src/export.cpp
  src/framing.cpp
  src/gps_decode.cpp
  src/gps_fix_time.cpp
  src/gps_log.cpp
  src/gps_records.cpp
  src/grammar.cpp
  src/imu_csv_reader.cpp
  src/imu_csv_writer.cpp
  src/imu_header.cpp
  src/imu_log.cpp
  src/imu_records.cpp
  src/named_fields.cpp
  src/parse_verdict.cpp
  src/read_file.cpp
  src/record_fields.cpp
  src/records.cpp
  src/ring.cpp
  src/section_machine.cpp
)
add_library(bbx::parse ALIAS bbx_parse)
target_include_directories(bbx_parse PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(bbx_parse PUBLIC cxx_std_20)
target_link_libraries(bbx_parse
  PUBLIC bbx::imu Eigen3::Eigen  # imported target: its headers are SYSTEM includes
  PRIVATE bbx::platform fmt::fmt nlohmann_json::nlohmann_json bbx::version)
bbx_target_warnings(bbx_parse)
