# Tests: one folder per kind, each with its own CMakeLists.txt.
#   unit/       core's formulas, lights, scene files, CLI (Catch2)
#   lab/        the lab under xvfb-run
#   grading/    the graders and the checks of the checks
#   fast/       fast path against the explained double path
#   stress/     numerical edge cases, error tables, fuzz regressions
#   photometry/ IES files, goniometric and area lights
#   cli/        the exit-code contract of every command and script
find_package(Catch2 2 REQUIRED)
include(Catch)

# One compiled Catch2 main for every test executable (it is the slow part to compile).
add_library(lightlab_catch_main STATIC ${CMAKE_CURRENT_SOURCE_DIR}/catch_main.cpp)
target_link_libraries(lightlab_catch_main PUBLIC Catch2::Catch2)

foreach(part unit lab grading fast stress photometry cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
