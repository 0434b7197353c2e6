# Beyond the local model (docs/global.md): shadows, interreflection, the white furnace, convergence.
add_executable(lightlab_global_tests
  test_global_settings.cpp test_furnace.cpp test_shadows.cpp test_convergence.cpp test_open_scenes.cpp
  test_local_identity.cpp test_ambient_fit.cpp)
target_link_libraries(lightlab_global_tests PRIVATE lightlab::core lightlab_catch_main nlohmann_json::nlohmann_json)
catch_discover_tests(lightlab_global_tests TEST_PREFIX "global: "
                     PROPERTIES LABELS global ENVIRONMENT "${LIGHTLAB_TEST_ENVIRONMENT}")

# The headless commands on scenes with `global`: runs the built `lightlab`.
if(TARGET lightlab)
  add_executable(lightlab_global_cli_tests test_global_cli.cpp)
  target_link_libraries(lightlab_global_cli_tests PRIVATE lightlab_catch_main nlohmann_json::nlohmann_json)
  target_compile_definitions(lightlab_global_cli_tests PRIVATE LIGHTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                               LIGHTLAB_BIN="$<TARGET_FILE:lightlab>")
  add_dependencies(lightlab_global_cli_tests lightlab)
  catch_discover_tests(lightlab_global_cli_tests TEST_PREFIX "global: "
                       PROPERTIES LABELS global ENVIRONMENT "${LIGHTLAB_TEST_ENVIRONMENT}")
endif()
