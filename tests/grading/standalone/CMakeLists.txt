# The grader on its own: core, the harness and lightlab_grade, nothing else (no SFML, no ImGui, no
# Catch2, no Highway: the grader checks against core's explained path, never the fast path). tests/grade configures this in build-grade/ when it is not given a built grader.
cmake_minimum_required(VERSION 3.25)
project(LightLabGrader LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
get_filename_component(LIGHTLAB_REPO_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../../.. ABSOLUTE)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(Threads REQUIRED)

set(LIGHTLAB_SCENES_DIR ${LIGHTLAB_REPO_ROOT}/scenes)
set(LIGHTLAB_BUILD_FAST OFF)
add_subdirectory(${LIGHTLAB_REPO_ROOT}/core ${PROJECT_BINARY_DIR}/core)
include(${LIGHTLAB_REPO_ROOT}/tests/grading/grader.cmake)
