# lightlab_bench: `lightlab bench`, run time against error for every path and variant (bench/README.md).
# Added by the top-level CMakeLists.txt before lab/, which links it and defines LIGHTLAB_HAVE_BENCH.
if(NOT TARGET lightlab_fast)
  message(STATUS "bench/: the fast path is not built, so neither is the benchmark")
  return()
endif()
file(GLOB LIGHTLAB_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(lightlab_bench STATIC ${LIGHTLAB_BENCH_SOURCES})
target_include_directories(lightlab_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# fma_peak.cpp re-includes itself through Highway's foreach_target.h.
target_link_libraries(lightlab_bench PUBLIC lightlab::core PRIVATE lightlab::fast hwy::hwy PkgConfig::STB)
target_compile_definitions(lightlab_bench PRIVATE "HWY_DISABLED_TARGETS=HWY_SSSE3")  # as in core/src/fast
# The benchmark scenes (S1.json and the skip scenes) are found here unless $LIGHTLAB_BENCH_DIR says otherwise.
target_compile_definitions(lightlab_bench PRIVATE LIGHTLAB_BENCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
include(${CMAKE_CURRENT_SOURCE_DIR}/photometry.cmake)   # the photometry section (docs/photometry.md#in-the-benchmark)
