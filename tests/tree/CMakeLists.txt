# The tree's own rules (label: tree): source file size in libs/ (issue 10, acceptance 3).
add_test(NAME tree.file_size COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/file_size_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(tree.file_size PROPERTIES LABELS tree)
