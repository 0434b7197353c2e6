# lightlab_fast: core's fast path (docs/performance.md). Its SIMD kernels are compiled once per
# instruction set by Google Highway (foreach_target) and chosen at run time, so a release build needs
# no -march flag and runs on any x86-64 or ARM64 (docs/performance.md, "Why Google Highway, and why no `-march=native`").
# Global: lightlab_fast is static, so whoever links it (lab/, bench/, tests/) links libhwy too.
find_package(hwy CONFIG QUIET)
if(TARGET hwy::hwy)
  set_target_properties(hwy::hwy PROPERTIES IMPORTED_GLOBAL TRUE)
else()
  pkg_check_modules(HWY REQUIRED IMPORTED_TARGET GLOBAL libhwy)
  add_library(hwy::hwy ALIAS PkgConfig::HWY)
endif()

file(GLOB LIGHTLAB_FAST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(lightlab_fast STATIC ${LIGHTLAB_FAST_SOURCES})
add_library(lightlab::fast ALIAS lightlab_fast)
# The kernel re-includes itself through foreach_target.h, which looks it up on the include path.
target_include_directories(lightlab_fast PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lightlab_fast PUBLIC lightlab::core PRIVATE hwy::hwy)
set_target_properties(lightlab_fast PROPERTIES POSITION_INDEPENDENT_CODE ON)
# SSSE3-only processors (before 2008) run the portable EMU128 code; not compiling SSSE3 saves build time.
target_compile_definitions(lightlab_fast PRIVATE "HWY_DISABLED_TARGETS=HWY_SSSE3")
# Whoever links the fast path (the lightlab program, tests, bench) can call registerFastShader().
target_compile_definitions(lightlab_fast INTERFACE LIGHTLAB_HAVE_FAST)
