# Stress tests (docs/numerics.md): defined behaviour at the edges of the model, the measured error of the
# float paths against the double reference, and replays of the fuzzers' corpora and regressions.
#
#   lightlab_stress_tests   Catch2, in ctest (about a minute at most in Release)
#   lightlab_error_table    the measurement program behind the table in docs/numerics.md (10^7 samples:
#                           run by hand, `build/bin/lightlab_error_table --markdown table.md`)

# The measurement, shared by the program and the tests.
add_library(lightlab_error_measurement STATIC error_measurement.cpp fast_path_hook.cpp)
target_include_directories(lightlab_error_measurement PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lightlab_error_measurement PUBLIC lightlab::core)
# The fast path, where it is built (core/src/fast): measured and tested like the explained float path.
if(TARGET lightlab_fast)
  target_link_libraries(lightlab_error_measurement PUBLIC lightlab_fast)  # brings LIGHTLAB_HAVE_FAST
endif()

add_executable(lightlab_error_table error_table_main.cpp)
target_link_libraries(lightlab_error_table PRIVATE lightlab_error_measurement)

# The fuzzers' property checks (fuzz/harness), compiled here with the project's compiler so that every
# corpus file and every regression input is replayed in ctest, with or without clang.
set(LIGHTLAB_FUZZ_HARNESS_DIR ${PROJECT_SOURCE_DIR}/fuzz/harness)
file(GLOB LIGHTLAB_FUZZ_HARNESS_SOURCES CONFIGURE_DEPENDS ${LIGHTLAB_FUZZ_HARNESS_DIR}/*.cpp)

file(GLOB LIGHTLAB_STRESS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(lightlab_stress_tests ${LIGHTLAB_STRESS_TEST_SOURCES} ${LIGHTLAB_FUZZ_HARNESS_SOURCES})
target_include_directories(lightlab_stress_tests PRIVATE ${LIGHTLAB_FUZZ_HARNESS_DIR})
target_link_libraries(lightlab_stress_tests PRIVATE lightlab_error_measurement lightlab_catch_main
                                                    nlohmann_json::nlohmann_json)
target_compile_definitions(lightlab_stress_tests PRIVATE LIGHTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(lightlab_stress_tests TEST_PREFIX "stress: "
                     PROPERTIES LABELS stress ENVIRONMENT "${LIGHTLAB_TEST_ENVIRONMENT}")
