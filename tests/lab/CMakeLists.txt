# The lab's tests. lightlab_lab_tests: its logic without a display (input adapter, steps, formula,
# cross-section, camera moves, progressive images, scripts, translations). lightlab_lab_xvfb_tests:
# the program end to end under xvfb-run (one lab start per test case, RESOURCE_LOCK xvfb).
add_executable(lightlab_lab_tests
  test_adapter.cpp test_i18n_script_options.cpp test_explain.cpp test_geometry_views.cpp test_images_session.cpp)
target_link_libraries(lightlab_lab_tests PRIVATE lightlab_app lightlab::core lightlab_catch_main)
if(TARGET lightlab_fast)
  target_link_libraries(lightlab_lab_tests PRIVATE lightlab_fast)
endif()
target_include_directories(lightlab_lab_tests PRIVATE ${CMAKE_SOURCE_DIR}/lab)
target_compile_definitions(lightlab_lab_tests PRIVATE LIGHTLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                      LIGHTLAB_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}")
catch_discover_tests(lightlab_lab_tests TEST_PREFIX "lab: "
                     PROPERTIES ENVIRONMENT "LIGHTLAB_SCENES=${CMAKE_SOURCE_DIR}/scenes")

find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  pkg_check_modules(LAB_TEST_STB REQUIRED IMPORTED_TARGET stb)
  add_executable(lightlab_lab_xvfb_tests test_lab_xvfb.cpp lab_process.cpp)
  target_link_libraries(lightlab_lab_xvfb_tests PRIVATE lightlab::core lightlab_catch_main nlohmann_json::nlohmann_json
                                                        PkgConfig::LAB_TEST_STB)
  target_compile_definitions(lightlab_lab_xvfb_tests PRIVATE LIGHTLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                             LIGHTLAB_BIN="$<TARGET_FILE:lightlab>"
                                                             LIGHTLAB_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}")
  add_dependencies(lightlab_lab_xvfb_tests lightlab)
  catch_discover_tests(lightlab_lab_xvfb_tests TEST_PREFIX "lab xvfb: "
                       PROPERTIES RESOURCE_LOCK xvfb TIMEOUT 400
                                  ENVIRONMENT "LIGHTLAB_SCENES=${CMAKE_SOURCE_DIR}/scenes")
else()
  message(WARNING "xvfb-run not found: the lab's end-to-end tests are not built (apt-get install xvfb xauth)")
endif()
