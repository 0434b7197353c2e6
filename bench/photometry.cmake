# The benchmark's photometry section (issue 7, bench/src/photometry_section.cpp) runs the photometry
# report's studies (tests/photometry/report). Their library is defined here, before tests/, so that
# `lightlab bench` has it even when the tests are not built; tests/photometry reuses this target.
set(LIGHTLAB_PHOTOMETRY_REPORT_DIR ${CMAKE_SOURCE_DIR}/tests/photometry/report)
add_library(lightlab_photometry_studies STATIC
  ${LIGHTLAB_PHOTOMETRY_REPORT_DIR}/interpolation_study.cpp
  ${LIGHTLAB_PHOTOMETRY_REPORT_DIR}/area_study.cpp
  ${LIGHTLAB_PHOTOMETRY_REPORT_DIR}/ies_flux_study.cpp
  ${LIGHTLAB_PHOTOMETRY_REPORT_DIR}/polar_study.cpp
  ${LIGHTLAB_PHOTOMETRY_REPORT_DIR}/plot.cpp)
target_include_directories(lightlab_photometry_studies PUBLIC ${LIGHTLAB_PHOTOMETRY_REPORT_DIR})
target_link_libraries(lightlab_photometry_studies PUBLIC lightlab::core PRIVATE PkgConfig::STB)
target_compile_definitions(lightlab_photometry_studies PRIVATE LIGHTLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(lightlab_bench PRIVATE lightlab_photometry_studies)
