# The photometry studies (docs/photometry.md, "In the benchmark"): the interpolation error against
# table resolution, each area estimator's error against the closed form, the IES files' flux, the
# polar plots. `lightlab bench` ends with them (bench/src/photometry_section.cpp); the measurement
# tool lightlab_photometry_report writes the figures in docs/images/; tests/photometry checks their
# numbers. Core only: built without the fast path too.
add_library(lightlab_photometry_studies STATIC
  interpolation_study.cpp area_study.cpp ies_flux_study.cpp polar_study.cpp plot.cpp)
target_include_directories(lightlab_photometry_studies PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lightlab_photometry_studies PUBLIC lightlab::core PRIVATE PkgConfig::STB)
target_compile_definitions(lightlab_photometry_studies PRIVATE LIGHTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The measurement tool behind docs/images/photometry-*.png (it measures, it does not judge):
#   lightlab_photometry_report [--quick] [--out DIR]   (default DIR: docs/images of the source tree)
add_executable(lightlab_photometry_report report_main.cpp)
target_link_libraries(lightlab_photometry_report PRIVATE lightlab_photometry_studies)
target_compile_definitions(lightlab_photometry_report PRIVATE LIGHTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
