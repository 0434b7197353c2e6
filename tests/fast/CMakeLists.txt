# The fast path against the explained double path (docs/performance.md): agreement on every preset and on
# randomised scenes, the plan's skips, the approximations' bounds, the SIMD targets. ~1 minute.
if(NOT TARGET lightlab_fast)
  return()
endif()
file(GLOB LIGHTLAB_FAST_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(lightlab_fast_tests ${LIGHTLAB_FAST_TEST_SOURCES})
target_link_libraries(lightlab_fast_tests PRIVATE lightlab::fast lightlab_catch_main)
# White-box tests of the kernels' power functions read the fast path's internal interface.
target_include_directories(lightlab_fast_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src/fast)
target_compile_definitions(lightlab_fast_tests PRIVATE LIGHTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                       LIGHTLAB_BIN="$<TARGET_FILE:lightlab>")
add_dependencies(lightlab_fast_tests lightlab)  # test_bench_command.cpp runs `lightlab bench --smoke`
catch_discover_tests(lightlab_fast_tests TEST_PREFIX "fast: "
                     PROPERTIES LABELS fast ENVIRONMENT "${LIGHTLAB_TEST_ENVIRONMENT}")
