# LightLab: a lab for the local lighting models of a first computer-graphics course.
# Parts (docs/design.md): core/ (the lighting library), lab/ (the lightlab program: headless
# commands, lab/student/ student mode, lab/app/ the window), exercises/ + solutions/ (student code),
# tests/ (Catch2 + graders), bench/ (benchmark and photometry studies).
#
# Works as the top-level project and as a subproject (add_subdirectory, tests/subproject/): every
# path below is relative to this project (PROJECT_/CMAKE_CURRENT_ variables), never to a parent's.
cmake_minimum_required(VERSION 3.25)
project(LightLab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Release unless told otherwise, but only when LightLab is the top-level project: a parent's build
# type is the parent's choice, and its cache is not ours to write.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Every executable lands in <build>/bin (README "Quick start"); as a subproject, in its own bin/.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

option(LIGHTLAB_BUILD_LAB "Build the interactive lab (needs SFML, Dear ImGui and OpenGL); OFF: everything else" ON)
option(LIGHTLAB_BUILD_TESTS "Build the Catch2 tests and graders" ${PROJECT_IS_TOP_LEVEL})
option(LIGHTLAB_BUILD_FAST "Build core's SIMD fast path and the benchmark (needs Google Highway)" ON)
option(LIGHTLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LIGHTLAB_WERROR "Treat compiler warnings as errors (the ci preset turns it on)" OFF)
option(LIGHTLAB_INSTALL "Add LightLab's install rules (a parent project decides for itself)" ${PROJECT_IS_TOP_LEVEL})

# The code base stays -Wall -Wextra -Wpedantic clean; in CI a warning fails the build.
add_compile_options(-Wall -Wextra -Wpedantic)
if(LIGHTLAB_WERROR)
  add_compile_options(-Werror)
endif()
if(LIGHTLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(Threads REQUIRED)

# Where the installed program finds its data, relative to its prefix (core/src/presets.cpp looks
# next to the executable first: bin/../share/lightlab/scenes).
include(GNUInstallDirs)
set(LIGHTLAB_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/lightlab)
# The lecture presets of a build-tree run (after $LIGHTLAB_SCENES and the installed location).
set(LIGHTLAB_SCENES_DIR ${PROJECT_SOURCE_DIR}/scenes)

add_subdirectory(core)
if(EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
# The student's exercise code as a library for `--impl student` and the lab's student mode
# (LIGHTLAB_STUDENT_DIR, default exercises/). Added before lab/ so the program can link it.
if(EXISTS ${PROJECT_SOURCE_DIR}/exercises/CMakeLists.txt)
  add_subdirectory(exercises)
endif()
add_subdirectory(lab)

if(LIGHTLAB_INSTALL)
  include(cmake/install.cmake)
endif()

if(LIGHTLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
