# Tests: one folder per kind, each with its own CMakeLists.txt, and one ctest label per kind
# (`ctest -L unit`, `ctest -L "fast|stress"`, `ctest -LE lab`):
#   unit/       core's formulas, lights, scene files, the CLI (Catch2)           label unit
#   repo/       the repository itself: every path, docs anchor and (E#) it cites exists   label unit
#   architecture/ the build's rules: layering, install                       label unit
#   lab/        the lab: its logic, and the program under xvfb-run             label lab
#   grading/    the graders, student mode and the checks of the checks          label grading
#   fast/       fast path against the explained double path                    label fast
#   stress/     numerical edge cases, error tables, fuzz regressions           label stress
#   photometry/ IES files, goniometric and area lights                          label photometry
#   spectral/   spectra, CIE colorimetry and colour rendering (colord-data)    label photometry
#   cli/        the exit-code contract of every command and script             label unit
#   global/     beyond the local model: shadows, interreflection, furnace      label global
# Test names: "<kind>: <what it checks>" (the lab's end-to-end tests: "lab xvfb: ...").
find_package(Catch2 2 REQUIRED)
include(Catch)

# One compiled Catch2 main for every test executable (it is the slow part to compile).
add_library(lightlab_catch_main STATIC ${CMAKE_CURRENT_SOURCE_DIR}/catch_main.cpp)
target_link_libraries(lightlab_catch_main PUBLIC Catch2::Catch2)

# The presets of this source tree, for every test that loads one by name.
set(LIGHTLAB_TEST_ENVIRONMENT "LIGHTLAB_SCENES=${PROJECT_SOURCE_DIR}/scenes")

set(_parts unit repo architecture grading fast stress photometry spectral cli global)
if(LIGHTLAB_BUILD_LAB)
  list(APPEND _parts lab)
endif()
foreach(part ${_parts})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
