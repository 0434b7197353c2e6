# LightLab: a lab for the local lighting models of a first computer-graphics course.
# Parts (see README): core/ (the lighting library), lab/ (the lightlab program),
# exercises/ + solutions/ (student code), tests/ (Catch2 + graders), bench/ (benchmark).
cmake_minimum_required(VERSION 3.25)
project(LightLab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Every executable lands in build/bin (README.md, "Quick start").
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(LIGHTLAB_BUILD_LAB "Build the interactive lab (needs SFML and Dear ImGui)" ON)
option(LIGHTLAB_BUILD_TESTS "Build the Catch2 tests and graders" ON)
option(LIGHTLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# Warnings are errors of style: the code base stays -Wall -Wextra -Wpedantic clean.
add_compile_options(-Wall -Wextra -Wpedantic)
if(LIGHTLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(Threads REQUIRED)

# Where the lecture presets live; the program also looks next to itself and in $LIGHTLAB_SCENES.
set(LIGHTLAB_SCENES_DIR ${CMAKE_SOURCE_DIR}/scenes)

add_subdirectory(core)
if(EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
# The student's exercise code as a library for `--impl student` and the lab's student mode
# (LIGHTLAB_STUDENT_DIR, default exercises/). Added before lab/ so the program can link it.
if(EXISTS ${CMAKE_SOURCE_DIR}/exercises/CMakeLists.txt)
  add_subdirectory(exercises)
endif()
add_subdirectory(lab)

if(LIGHTLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
