# Style, enforced in the test command (so in CI): the formatter over the whole tree. The linter
# (clang-tidy, the repository's curated .clang-tidy) over the pure cores' sources is
# deploy/tidy.sh, run by hand: not yet in the test command (its header says why).
find_program(SATYRR_CLANG_FORMAT NAMES clang-format-14 clang-format REQUIRED)
add_test(NAME tree_is_formatted_test
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/format_check.sh ${PROJECT_SOURCE_DIR} ${SATYRR_CLANG_FORMAT})
set_tests_properties(tree_is_formatted_test PROPERTIES LABELS unit TIMEOUT 300)
