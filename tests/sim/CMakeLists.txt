add_executable(bbx_sim_tests
  dlpf_test.cpp
  truth_test.cpp
  sensor_model_test.cpp
  scenarios_test.cpp
  determinism_test.cpp
  nmea_test.cpp
  dump_test.cpp
)
target_link_libraries(bbx_sim_tests PRIVATE bbx::sim bbx::parse GTest::gtest_main fmt::fmt)
target_compile_definitions(bbx_sim_tests PRIVATE
  BBX_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../testdata/scenarios")
bbx_target_warnings(bbx_sim_tests)
gtest_discover_tests(bbx_sim_tests PROPERTIES LABELS sim)
if(TARGET bbx-sim)
  add_test(NAME sim.cli_determinism
           COMMAND ${CMAKE_COMMAND} -DSIM=$<TARGET_FILE:bbx-sim>
                   -DSCENARIO=${CMAKE_CURRENT_SOURCE_DIR}/../../testdata/scenarios/side_impact.json
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_out -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_determinism.cmake)
  set_tests_properties(sim.cli_determinism PROPERTIES LABELS sim)
endif()
