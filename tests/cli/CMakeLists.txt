# The exit-code contract of every command (cli_contract.sh): lightlab and its subcommands, tests/grade,
# make-autograder-zip and export-handout; --help, usage errors and bad input.
if(TARGET lightlab_grade)
  set(_tools $<TARGET_FILE_DIR:lightlab_grade>)
else()
  set(_tools "")
endif()
add_test(NAME "cli: exit_code_contract"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_contract.sh $<TARGET_FILE:lightlab> ${CMAKE_CURRENT_SOURCE_DIR}/../..
                 ${CMAKE_CURRENT_BINARY_DIR}/cli-contract "${_tools}")
set_tests_properties("cli: exit_code_contract" PROPERTIES TIMEOUT 300 LABELS unit)
