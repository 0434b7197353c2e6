# Photometry (docs/photometry.md): IES LM-63 files, goniometric tables, area lights with closed-form references.
# One test executable; every TEST_CASE is its own ctest test (catch_discover_tests).
add_executable(lightlab_photometry_tests
  test_ies_real_files.cpp
  test_ies_reader.cpp
  test_ies_malformed.cpp
  test_ies_table.cpp
  test_flux.cpp
  test_interpolation.cpp
  test_area_closed_form.cpp
  test_area_sampling.cpp
  test_area_limit.cpp
  test_photometry_scenes.cpp
  test_polar_plot.cpp
  test_check_command.cpp
  test_bench_photometry.cpp)
target_include_directories(lightlab_photometry_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lightlab_photometry_tests PRIVATE lightlab::core lightlab_catch_main)
target_compile_definitions(lightlab_photometry_tests PRIVATE LIGHTLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
if(TARGET lightlab)
  # The CLI test runs the real program (`lightlab check FILE.ies`), built by the same build.
  target_compile_definitions(lightlab_photometry_tests PRIVATE LIGHTLAB_EXECUTABLE="$<TARGET_FILE:lightlab>")
  if(TARGET lightlab_bench)
    # test_bench_photometry.cpp runs `lightlab bench --smoke` (the benchmark is built with the fast path).
    target_compile_definitions(lightlab_photometry_tests PRIVATE LIGHTLAB_BENCH_BUILT)
  endif()
endif()
catch_discover_tests(lightlab_photometry_tests TEST_PREFIX "photometry.")

# The measurement tool behind docs/images/photometry-*.png (not a test: it measures, it does not judge).
#   lightlab_photometry_report [--quick] [--out DIR]   (default DIR: docs/images of the source tree)
# The studies are a library too, so that `lightlab bench` can run them (studies.hpp).
# bench/photometry.cmake defines the library already when the benchmark is built.
if(NOT TARGET lightlab_photometry_studies)
  add_library(lightlab_photometry_studies STATIC
    report/interpolation_study.cpp
    report/area_study.cpp
    report/ies_flux_study.cpp
    report/polar_study.cpp
    report/plot.cpp)
  target_include_directories(lightlab_photometry_studies PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/report)
  target_link_libraries(lightlab_photometry_studies PUBLIC lightlab::core PRIVATE PkgConfig::STB)
  target_compile_definitions(lightlab_photometry_studies PRIVATE LIGHTLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
add_executable(lightlab_photometry_report report/report_main.cpp)
target_link_libraries(lightlab_photometry_report PRIVATE lightlab_photometry_studies)
target_compile_definitions(lightlab_photometry_report PRIVATE LIGHTLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# Smoke test: the tool runs and writes its files (its numbers are checked by the unit tests above).
add_test(NAME "photometry.report tool writes its CSV and PNG files (quick)"
         COMMAND lightlab_photometry_report --quick --out ${CMAKE_CURRENT_BINARY_DIR}/report-quick)
