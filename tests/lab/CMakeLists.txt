# The lab's tests. lightlab_lab_tests: its logic without a display (input adapter, steps, formula,
# cross-section, camera moves, progressive images, scripts, translations). lightlab_lab_xvfb_tests:
# the program end to end under xvfb-run (one lab start per test case, each on its own display:
# lab_process.cpp picks a display number per process, so they run side by side under ctest -j).
add_executable(lightlab_lab_tests
  test_adapter.cpp test_i18n_script_options.cpp test_explain.cpp test_geometry_views.cpp test_images_session.cpp
  test_photometry_view.cpp test_keys_words.cpp test_views_overlays.cpp test_legibility.cpp test_spectrum_view.cpp
  test_global_image.cpp)
target_link_libraries(lightlab_lab_tests PRIVATE lightlab_app lightlab::core lightlab_catch_main)
if(TARGET lightlab_student)
  target_link_libraries(lightlab_lab_tests PRIVATE lightlab_student)  # lightlab_app calls into student mode
endif()
if(TARGET lightlab_fast)
  target_link_libraries(lightlab_lab_tests PRIVATE lightlab_fast)
endif()
target_include_directories(lightlab_lab_tests PRIVATE ${PROJECT_SOURCE_DIR}/lab)
target_compile_definitions(lightlab_lab_tests PRIVATE LIGHTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                      LIGHTLAB_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}")
catch_discover_tests(lightlab_lab_tests TEST_PREFIX "lab: "
                     PROPERTIES LABELS lab ENVIRONMENT "${LIGHTLAB_TEST_ENVIRONMENT}")

find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  pkg_check_modules(LAB_TEST_STB REQUIRED IMPORTED_TARGET stb)
  add_executable(lightlab_lab_xvfb_tests test_lab_xvfb.cpp test_photometry_xvfb.cpp test_one_pixel_xvfb.cpp
                 test_views_xvfb.cpp test_spectrum_xvfb.cpp test_global_xvfb.cpp
                 lab_process.cpp)
  target_link_libraries(lightlab_lab_xvfb_tests PRIVATE lightlab::core lightlab_catch_main nlohmann_json::nlohmann_json
                                                        PkgConfig::LAB_TEST_STB)
  target_compile_definitions(lightlab_lab_xvfb_tests PRIVATE LIGHTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                             LIGHTLAB_BIN="$<TARGET_FILE:lightlab>"
                                                             LIGHTLAB_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}")
  add_dependencies(lightlab_lab_xvfb_tests lightlab)
  catch_discover_tests(lightlab_lab_xvfb_tests TEST_PREFIX "lab xvfb: "
                       PROPERTIES LABELS lab TIMEOUT 400
                                  ENVIRONMENT "${LIGHTLAB_TEST_ENVIRONMENT}")
  # The lab's legibility at projector sizes (docs/lab.md#layout-and-legibility): one lab per window size.
  add_executable(lightlab_legibility_xvfb_tests test_legibility_xvfb.cpp lab_process.cpp)
  target_link_libraries(lightlab_legibility_xvfb_tests PRIVATE lightlab::core lightlab_catch_main
                                                               nlohmann_json::nlohmann_json PkgConfig::LAB_TEST_STB)
  target_compile_definitions(lightlab_legibility_xvfb_tests PRIVATE LIGHTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                                    LIGHTLAB_BIN="$<TARGET_FILE:lightlab>"
                                                                    LIGHTLAB_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}")
  add_dependencies(lightlab_legibility_xvfb_tests lightlab)
  catch_discover_tests(lightlab_legibility_xvfb_tests TEST_PREFIX "lab xvfb: "
                       PROPERTIES LABELS lab TIMEOUT 400
                                  ENVIRONMENT "${LIGHTLAB_TEST_ENVIRONMENT}")
  # The sweep over every size, language, layout and preset (every scene of scenes/): one test per window size.
  foreach(_size 1024x768 1280x720 1600x900 1920x1080)
    add_test(NAME "lab xvfb: legibility sweep at ${_size}"
             COMMAND lightlab_legibility_xvfb_tests "legibility sweep at ${_size}")
    set_tests_properties("lab xvfb: legibility sweep at ${_size}" PROPERTIES
                         LABELS lab TIMEOUT 600
                         ENVIRONMENT "${LIGHTLAB_TEST_ENVIRONMENT}")
  endforeach()
else()
  message(WARNING "xvfb-run not found: the lab's end-to-end tests are not built (apt-get install xvfb xauth)")
endif()

# Student mode (docs/exercises.md) with a deliberately wrong student: the lab's own objects (lightlab_commands,
# lightlab_app, main.cpp) linked a second time, with a student library built from solutions/ and one
# wrong file of the grader's submissions (the cutoff angle passed to std::cos in degrees: the spot's
# cone shrinks from 25° to about 7.6°). Only main.cpp and the thirteen small exercise files are
# compiled again; the student bridge's objects are shared with lightlab.
set(_wrong ${PROJECT_SOURCE_DIR}/tests/grading/submissions/wrong/ex08_degrees_as_radians/ex08_spot_factor.cpp)
if(TARGET lightlab_student_bridge AND EXISTS ${PROJECT_SOURCE_DIR}/solutions AND EXISTS ${_wrong} AND XVFB_RUN)
  file(READ ${PROJECT_SOURCE_DIR}/exercises/manifest.json _manifest_json)
  string(JSON _count LENGTH "${_manifest_json}" exercises)
  math(EXPR _last "${_count} - 1")
  set(_files "")
  foreach(i RANGE ${_last})
    string(JSON _file GET "${_manifest_json}" exercises ${i} file)
    if(_file STREQUAL "ex08_spot_factor.cpp")
      list(APPEND _files ${_wrong})
    else()
      list(APPEND _files ${PROJECT_SOURCE_DIR}/solutions/${_file})
    endif()
  endforeach()
  add_library(lightlab_lab_wrong_student_exercises OBJECT ${_files})
  target_link_libraries(lightlab_lab_wrong_student_exercises PRIVATE lightlab_exercise_headers)
  add_library(lightlab_lab_wrong_student STATIC $<TARGET_OBJECTS:lightlab_student_bridge>
                                                $<TARGET_OBJECTS:lightlab_lab_wrong_student_exercises>)
  target_link_libraries(lightlab_lab_wrong_student PUBLIC lightlab::core PRIVATE nlohmann_json::nlohmann_json)
  add_executable(lightlab_wrong_student ${PROJECT_SOURCE_DIR}/lab/main.cpp)
  target_link_libraries(lightlab_wrong_student PRIVATE lightlab_commands lightlab_app lightlab_lab_wrong_student lightlab::core)
  if(TARGET lightlab_fast)
    target_link_libraries(lightlab_wrong_student PRIVATE lightlab_fast)
  endif()
endif()

# Student mode's own tests: its lab-side logic without a display (in lightlab_lab_tests), and the
# lab end to end under xvfb-run with the stubs and, where solutions/ exists, the wrong ex08 above.
target_sources(lightlab_lab_tests PRIVATE test_student_mode.cpp)
if(XVFB_RUN)
  add_executable(lightlab_student_xvfb_tests test_student_xvfb.cpp lab_process.cpp)
  target_link_libraries(lightlab_student_xvfb_tests PRIVATE lightlab::core lightlab_catch_main nlohmann_json::nlohmann_json
                                                            PkgConfig::LAB_TEST_STB)
  target_compile_definitions(lightlab_student_xvfb_tests PRIVATE LIGHTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                                 LIGHTLAB_BIN="$<TARGET_FILE:lightlab>"
                                                                 LIGHTLAB_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}")
  add_dependencies(lightlab_student_xvfb_tests lightlab)
  if(TARGET lightlab_wrong_student)
    target_compile_definitions(lightlab_student_xvfb_tests PRIVATE LIGHTLAB_WRONG_STUDENT_BIN="$<TARGET_FILE:lightlab_wrong_student>")
    add_dependencies(lightlab_student_xvfb_tests lightlab_wrong_student)
  endif()
  catch_discover_tests(lightlab_student_xvfb_tests TEST_PREFIX "lab xvfb: "
                       PROPERTIES LABELS lab TIMEOUT 400
                                  ENVIRONMENT "${LIGHTLAB_TEST_ENVIRONMENT}")
endif()
