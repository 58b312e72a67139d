# libs/report and bbx-report tests (ctest label `report`; the browser test also `browser`).
# Built when libs/report is (it needs the npm packages of scripts/install-deps.sh).
if(NOT TARGET bbx::report)
  return()
endif()
set(rig ${PROJECT_SOURCE_DIR}/testdata/rig)
set(crash ${rig}/city_drive_frontal_crash/dump.txt)
set(factory ${rig}/factory_calibration/dump.txt)
set(work ${CMAKE_CURRENT_BINARY_DIR})

add_executable(bbx_report_tests report_test.cpp)
target_include_directories(bbx_report_tests PRIVATE ${PROJECT_SOURCE_DIR}/libs/report/src)
target_link_libraries(bbx_report_tests PRIVATE bbx::report bbx::io nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(bbx_report_tests PRIVATE BBX_RIG_DIR="${rig}")
bbx_target_warnings(bbx_report_tests)
gtest_discover_tests(bbx_report_tests PROPERTIES LABELS report DISCOVERY_TIMEOUT 60)

# The same dump and calibration through bbx-calib, bbx-event, bbx-nav and bbx-report.
add_test(NAME report.setup
         COMMAND bash -c "set -e; rm -rf '${work}/cmp'; mkdir -p '${work}/cmp'
           $<TARGET_FILE:bbx-calib> factory '${factory}' -o '${work}/cmp/calib.json' >/dev/null
           $<TARGET_FILE:bbx-event> '${crash}' --calib '${work}/cmp/calib.json' -o '${work}/cmp/event' -q
           $<TARGET_FILE:bbx-nav> '${crash}' --calib '${work}/cmp/calib.json' -o '${work}/cmp/nav.csv' >/dev/null
           $<TARGET_FILE:bbx-report> '${crash}' --calib '${work}/cmp/calib.json' --factory '${factory}' --case case=T-1 --date 2026-12-16 -o '${work}/cmp/report' --no-pdf -q")
set_tests_properties(report.setup PROPERTIES LABELS report FIXTURES_SETUP report_outputs)

find_program(BBX_NODE node)
if(BBX_NODE)
  add_test(NAME report.tables_match
           COMMAND ${BBX_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/tables_test.cjs ${work}/cmp/report/report.html
                   ${work}/cmp/event ${work}/cmp/nav.csv)
  set_tests_properties(report.tables_match PROPERTIES LABELS report FIXTURES_REQUIRED report_outputs)
  add_test(NAME report.browser
           COMMAND ${BBX_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.cjs ${BBX_NPM_DIR}
                   ${work}/cmp/report/report.html ${work}/event-section.png 1)
  set_tests_properties(report.browser PROPERTIES LABELS "report;browser" FIXTURES_REQUIRED report_outputs TIMEOUT 120)
else()
  message(WARNING "node not found: report.tables_match and report.browser not registered")
endif()
add_test(NAME report.deterministic
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deterministic_test.sh $<TARGET_FILE:bbx-report> ${crash} ${factory} ${work}/det)
set_tests_properties(report.deterministic PROPERTIES LABELS report)
add_test(NAME report.pdf
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pdf_test.sh $<TARGET_FILE:bbx-report> ${crash} ${factory} ${work}/pdf 1)
set_tests_properties(report.pdf PROPERTIES LABELS "report;browser" TIMEOUT 180)
