# Unit tests of core: formulas, lights, the explained path, scene files, rendering; and the CLI contract.
add_executable(lightlab_unit_tests
  test_lighting_terms.cpp test_lights.cpp test_light_flux.cpp test_shade_explained.cpp test_mutations.cpp test_scene_io.cpp
  test_render.cpp)
target_link_libraries(lightlab_unit_tests PRIVATE lightlab::core lightlab_catch_main)
target_compile_definitions(lightlab_unit_tests PRIVATE LIGHTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(lightlab_unit_tests TEST_PREFIX "unit: "
                     PROPERTIES LABELS unit ENVIRONMENT "${LIGHTLAB_TEST_ENVIRONMENT}")

# The command line as scripts use it (docs/design.md): runs the built `lightlab`.
add_executable(lightlab_cli_tests test_cli.cpp)
target_link_libraries(lightlab_cli_tests PRIVATE lightlab::core lightlab_catch_main nlohmann_json::nlohmann_json)
target_compile_definitions(lightlab_cli_tests PRIVATE LIGHTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                      LIGHTLAB_BIN="$<TARGET_FILE:lightlab>")
add_dependencies(lightlab_cli_tests lightlab)
catch_discover_tests(lightlab_cli_tests TEST_PREFIX "cli: "
                     PROPERTIES LABELS unit ENVIRONMENT "${LIGHTLAB_TEST_ENVIRONMENT}")
