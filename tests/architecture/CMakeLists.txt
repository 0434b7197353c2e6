# The build's own rules, in ctest with label unit (docs/design.md):
#   unit: layering ...        check_layering.sh: every #include keeps to its part's rules
#   unit: layering self-test  the same check rejects each forbidden include on a scratch tree
#   unit: install ...         install_test.sh: `cmake --install` gives a program that runs on its own
find_program(LIGHTLAB_BASH bash REQUIRED)
add_test(NAME "unit: layering: core, exercises, solutions and the headless lab include only what they may"
         COMMAND ${LIGHTLAB_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.sh ${PROJECT_SOURCE_DIR})
add_test(NAME "unit: layering self-test: each forbidden include is rejected, a clean tree passes"
         COMMAND ${LIGHTLAB_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.sh --self-test)
set_tests_properties("unit: layering: core, exercises, solutions and the headless lab include only what they may"
                     "unit: layering self-test: each forbidden include is rejected, a clean tree passes"
                     PROPERTIES LABELS unit TIMEOUT 180)
if(NOT LIGHTLAB_INSTALL)
  return()
endif()
add_test(NAME "unit: install: the installed lightlab finds its presets and data without the source tree"
         COMMAND ${LIGHTLAB_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties("unit: install: the installed lightlab finds its presets and data without the source tree"
                     PROPERTIES LABELS unit TIMEOUT 120)
