# lab: the `lightlab` program (docs/design.md). Three parts, each its own library:
#   commands/  the headless subcommands (render, shade, check, presets): core only
#   student/   student mode's bridge to the exercises: core and exercises/ only
#   app/       the interactive lab: SFML, Dear ImGui and OpenGL (LIGHTLAB_BUILD_LAB)
# With LIGHTLAB_BUILD_LAB=OFF the program is built without app/ (no_lab.cpp says so when asked to open
# the lab);
# every headless command, `--impl student` and `bench` work as before, and nothing links a UI library.
file(GLOB LIGHTLAB_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_library(lightlab_commands STATIC ${LIGHTLAB_COMMAND_SOURCES})
target_include_directories(lightlab_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lightlab_commands PUBLIC lightlab::core)
target_compile_definitions(lightlab_commands PRIVATE LIGHTLAB_VERSION="${LightLab_VERSION}")  # `lightlab --version`

add_subdirectory(student)

if(LIGHTLAB_BUILD_LAB)
  # The interactive application: everything under app/. Its folders show the layers: state/, views/,
  # script/ and i18n/ compute from core without a UI library; ui/ is what needs ImGui or SFML
  # (tests/architecture/check_layering.sh holds them to it).
  file(GLOB_RECURSE LIGHTLAB_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
  add_library(lightlab_app STATIC ${LIGHTLAB_APP_SOURCES})
  target_include_directories(lightlab_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(lightlab_app PUBLIC lightlab::core)
  if(TARGET lightlab_student)
    # Student mode: the lab's code sees the student library's header; which student library it is
    # linked with is the program's choice (lightlab: exercises/; the tests: wrong answers too).
    target_include_directories(lightlab_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/student/include)
    target_compile_definitions(lightlab_app PUBLIC LIGHTLAB_HAVE_STUDENT)
  endif()
  include(${CMAKE_CURRENT_SOURCE_DIR}/app/app.cmake)   # SFML / ImGui / OpenGL wiring of the lab
else()
  # lab::runLab without a window: says how this lightlab was built.
  add_library(lightlab_app STATIC ${CMAKE_CURRENT_SOURCE_DIR}/no_lab.cpp)
  target_include_directories(lightlab_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(lightlab_app PUBLIC lightlab::core)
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
