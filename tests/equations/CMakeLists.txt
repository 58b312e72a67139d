# docs/equations.md against the tree (label: equations): every thesis tag in the code has a row,
# every row points at code that holds it, one citation style per source.
add_executable(bbx_equations_tests equations_test.cpp)
target_link_libraries(bbx_equations_tests PRIVATE GTest::gtest GTest::gtest_main)
target_compile_definitions(bbx_equations_tests PRIVATE BBX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
bbx_target_warnings(bbx_equations_tests)
gtest_discover_tests(bbx_equations_tests PROPERTIES LABELS equations DISCOVERY_TIMEOUT 60)
