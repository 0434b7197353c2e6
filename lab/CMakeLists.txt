# lab: the `lightlab` program. Headless subcommands (commands/) and the interactive lab (app/).
file(GLOB LIGHTLAB_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_library(lightlab_commands STATIC ${LIGHTLAB_COMMAND_SOURCES})
target_include_directories(lightlab_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lightlab_commands PUBLIC lightlab::core)
target_compile_definitions(lightlab_commands PRIVATE LIGHTLAB_VERSION="${LightLab_VERSION}")  # `lightlab --version`

# The interactive application: everything under app/ (added to by the lab's panels).
file(GLOB_RECURSE LIGHTLAB_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_library(lightlab_app STATIC ${LIGHTLAB_APP_SOURCES})
target_include_directories(lightlab_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lightlab_app PUBLIC lightlab::core)
if(TARGET lightlab_student)
  # Student mode (issue 4): the lab's code sees the student library's header; which student library
  # it is linked with is the program's choice (lightlab: exercises/; the tests: wrong answers too).
  target_include_directories(lightlab_app PUBLIC ${CMAKE_SOURCE_DIR}/exercises/student_mode/include)
  target_compile_definitions(lightlab_app PUBLIC LIGHTLAB_HAVE_STUDENT)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/app.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/app/app.cmake)   # SFML / ImGui / OpenGL wiring of the lab
endif()

add_executable(lightlab main.cpp)
target_link_libraries(lightlab PRIVATE lightlab_commands lightlab_app lightlab::core)
if(TARGET lightlab_bench)
  target_link_libraries(lightlab PRIVATE lightlab_bench)
  target_compile_definitions(lightlab PRIVATE LIGHTLAB_HAVE_BENCH)
endif()
if(TARGET lightlab_fast)
  target_link_libraries(lightlab PRIVATE lightlab_fast)
endif()
if(TARGET lightlab_student)
  target_link_libraries(lightlab PRIVATE lightlab_student)
  target_compile_definitions(lightlab PRIVATE LIGHTLAB_HAVE_STUDENT)
endif()
