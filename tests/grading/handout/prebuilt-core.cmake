# core in the student handout: prebuilt (docs/grading.md#the-handout-without-core-source). The lab,
# student mode and the grader link these libraries exactly as they link core built from source; the
# headers in include/ declare the formulas without their code. Written as core/CMakeLists.txt by
# tests/grading/export-handout (from tests/grading/handout/prebuilt-core.cmake).
foreach(_lib lightlab_core)
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/lib/lib${_lib}.a)
    message(FATAL_ERROR "${CMAKE_CURRENT_SOURCE_DIR}/lib/lib${_lib}.a is missing: this copy of LightLab ships core "
                        "as a prebuilt library, and it is not there (ask the course staff for a new copy)")
  endif()
endforeach()

add_library(lightlab_core STATIC IMPORTED GLOBAL)
add_library(lightlab::core ALIAS lightlab_core)
set_target_properties(lightlab_core PROPERTIES IMPORTED_LOCATION ${CMAKE_CURRENT_SOURCE_DIR}/lib/liblightlab_core.a
                                               INTERFACE_INCLUDE_DIRECTORIES ${CMAKE_CURRENT_SOURCE_DIR}/include)
# What the library was compiled with: its users link it (a static library brings no dependencies).
target_link_libraries(lightlab_core INTERFACE glm::glm Threads::Threads nlohmann_json::nlohmann_json PkgConfig::STB)
target_compile_features(lightlab_core INTERFACE cxx_std_20)

if((NOT DEFINED LIGHTLAB_BUILD_FAST OR LIGHTLAB_BUILD_FAST) AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/lib/liblightlab_fast.a)
  # The fast path's SIMD kernels were compiled with Google Highway; its library resolves them at run time.
  find_package(hwy CONFIG QUIET)
  if(TARGET hwy::hwy)
    set_target_properties(hwy::hwy PROPERTIES IMPORTED_GLOBAL TRUE)
  else()
    pkg_check_modules(HWY REQUIRED IMPORTED_TARGET GLOBAL libhwy)
    add_library(hwy::hwy ALIAS PkgConfig::HWY)
  endif()
  add_library(lightlab_fast STATIC IMPORTED GLOBAL)
  add_library(lightlab::fast ALIAS lightlab_fast)
  set_target_properties(lightlab_fast PROPERTIES IMPORTED_LOCATION ${CMAKE_CURRENT_SOURCE_DIR}/lib/liblightlab_fast.a)
  target_link_libraries(lightlab_fast INTERFACE lightlab::core hwy::hwy)
  target_compile_definitions(lightlab_fast INTERFACE LIGHTLAB_HAVE_FAST)
endif()
