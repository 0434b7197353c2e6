# The repository's references: every path, docs anchor and equation number that a comment, doc or
# script names exists in the tree (docs/design.md#reference-check). Plain bash and grep.
add_test(NAME references.resolve
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_references.sh ${PROJECT_SOURCE_DIR})
add_test(NAME references.checker_catches_each_kind
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_references_selftest.sh
                 ${CMAKE_CURRENT_SOURCE_DIR}/check_references.sh)
set_tests_properties(references.resolve references.checker_catches_each_kind PROPERTIES LABELS unit TIMEOUT 300)
