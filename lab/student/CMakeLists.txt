# Student mode (docs/exercises.md): the bridge between the student's exercise functions (float,
# exercises/) and core (double). `lightlab render --impl student` and the lab's student mode shade
# with the student's functions where they are implemented and with core elsewhere. Needs core and the
# exercises' library (exercises/CMakeLists.txt), no UI: it is built with LIGHTLAB_BUILD_LAB=OFF too.
if(NOT TARGET lightlab_student_exercises)
  return()
endif()

# An object library, so that tests can link the bridge with other exercise files too
# (tests/grading/student_mode/, tests/lab/).
file(GLOB _bridge_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(lightlab_student_bridge OBJECT ${_bridge_sources})
target_include_directories(lightlab_student_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lightlab_student_bridge PUBLIC lightlab::core
                                              PRIVATE lightlab_exercise_headers lightlab_student_manifest
                                                      nlohmann_json::nlohmann_json)
set_target_properties(lightlab_student_bridge PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(lightlab_student STATIC $<TARGET_OBJECTS:lightlab_student_bridge> $<TARGET_OBJECTS:lightlab_student_exercises>)
target_include_directories(lightlab_student PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lightlab_student PUBLIC lightlab::core PRIVATE nlohmann_json::nlohmann_json)
