# core's libraries as the handout ships them (docs/grading.md#the-handout-without-core-source):
# liblightlab_core.a and liblightlab_fast.a in B/lib, built from this repository's core/.
# tests/grading/export-handout configures and builds this, then lays out HANDOUT/core (the libraries,
# core's public headers with ../core-headers/ over them, ../prebuilt-core.cmake as its CMakeLists.txt):
#   cmake -S tests/grading/handout/core-library -B B && cmake --build B
# The libraries are compiled by this machine's compiler for its C++ library: export on the course's
# Debian release, which the students' machines and the autograder run.
cmake_minimum_required(VERSION 3.25)
project(LightLabCoreLibrary LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
get_filename_component(_repo ${CMAKE_CURRENT_SOURCE_DIR}/../../../.. ABSOLUTE)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(Threads REQUIRED)

# The presets, from the program in HANDOUT/build/bin or HANDOUT/build-grade/bin: ../../scenes (core
# turns LIGHTLAB_INSTALL_DATADIR into the path from bin/); else scenes/ below the working folder.
set(LIGHTLAB_SCENES_DIR scenes)
set(LIGHTLAB_INSTALL_DATADIR ..)
option(LIGHTLAB_BUILD_FAST "Build core's SIMD fast path (needs Google Highway)" ON)
add_subdirectory(${_repo}/core ${PROJECT_BINARY_DIR}/core)

