# A course's own project that vendors LightLab with add_subdirectory (tests/stages/subproject.sh
# builds it in CI):
#   cmake -S tests/subproject -B build-subproject -DLIGHTLAB_SOURCE=<this repository>
# It links lightlab::core into a program of its own and builds LightLab's `lightlab`; LightLab must
# find its own files (exercises/manifest.json, scenes/) and leave the parent's cache alone.
cmake_minimum_required(VERSION 3.25)
project(CourseUsingLightLab LANGUAGES C CXX)

get_filename_component(_default_source ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(LIGHTLAB_SOURCE ${_default_source} CACHE PATH "The LightLab source tree to vendor")
set(LIGHTLAB_BUILD_LAB OFF CACHE BOOL "")   # a course's server: no window
add_subdirectory(${LIGHTLAB_SOURCE} lightlab)

add_executable(course_shades_a_point course_shades_a_point.cpp)
target_link_libraries(course_shades_a_point PRIVATE lightlab::core)
