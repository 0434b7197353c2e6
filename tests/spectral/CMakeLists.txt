# Spectral light and colour: the CGATS reader, spectra, colorimetry against CIE's published values
# (docs/spectral.md). One test executable; every TEST_CASE is its own ctest test (catch_discover_tests).
# The tests read the CIE tables of the Debian package colord-data (run.sh installs it).
add_executable(lightlab_spectral_tests
  test_cgats_reader.cpp
  test_cgats_malformed.cpp
  test_spectrum.cpp
  test_colord_data.cpp
  test_chromaticity.cpp
  test_cct.cpp
  test_colour_rendering.cpp
  test_white_balance.cpp
  test_ciede2000.cpp
  test_check_spectrum.cpp
  test_fuzz_spectrum_replay.cpp
  # fuzz_spectrum's property check (and the shared InputError check), replayed on the corpus here.
  ${PROJECT_SOURCE_DIR}/fuzz/harness/spectrum_check.cpp
  ${PROJECT_SOURCE_DIR}/fuzz/harness/scene_check.cpp)
target_include_directories(lightlab_spectral_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/fuzz/harness)
target_link_libraries(lightlab_spectral_tests PRIVATE lightlab::core lightlab_catch_main)
target_compile_definitions(lightlab_spectral_tests PRIVATE LIGHTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TARGET lightlab)
  # The CLI test runs the real program (`lightlab check D65`), built by the same build.
  target_compile_definitions(lightlab_spectral_tests PRIVATE LIGHTLAB_EXECUTABLE="$<TARGET_FILE:lightlab>")
endif()
catch_discover_tests(lightlab_spectral_tests TEST_PREFIX "spectral: " PROPERTIES LABELS photometry)

# Spectra in scenes and the model per wavelength (E34), on both paths: a second executable, since it
# needs the fast path too.
add_executable(lightlab_spectral_scene_tests test_spectral_scene.cpp test_spectral_model.cpp test_spectral_fast.cpp
  test_spectral_presets.cpp
  test_spectral_cli.cpp)
target_include_directories(lightlab_spectral_scene_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lightlab_spectral_scene_tests PRIVATE lightlab::core lightlab::fast lightlab_catch_main
                      nlohmann_json::nlohmann_json)
target_compile_definitions(lightlab_spectral_scene_tests PRIVATE LIGHTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TARGET lightlab)
  target_compile_definitions(lightlab_spectral_scene_tests PRIVATE LIGHTLAB_EXECUTABLE="$<TARGET_FILE:lightlab>")
endif()
catch_discover_tests(lightlab_spectral_scene_tests TEST_PREFIX "spectral: " PROPERTIES LABELS photometry)

# The metamer of scenes/13-metamerism.json, derived again from colord's tables by the documented
# construction (tests/spectral/metamer_pair.py, plain python3) and compared with the scene file.
find_program(LIGHTLAB_PYTHON3 python3)
if(LIGHTLAB_PYTHON3)
  add_test(NAME "spectral: the metamerism preset's metamer is re-derived from colord's tables by metamer_pair.py"
           COMMAND ${LIGHTLAB_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/metamer_pair.py --check
                   ${PROJECT_SOURCE_DIR}/scenes/13-metamerism.json)
  set_tests_properties("spectral: the metamerism preset's metamer is re-derived from colord's tables by metamer_pair.py"
                       PROPERTIES LABELS photometry)
endif()
