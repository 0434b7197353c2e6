# core: the lighting library. GLM, nlohmann-json and stb_image_write only: no UI, no SFML, no ImGui.
# Sources are globbed so that each part (lights, scene files, fast path, photometry) can add files
# without editing a shared list.
file(GLOB_RECURSE LIGHTLAB_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# The fast path brings its own target (SIMD dispatch needs its own flags).
list(FILTER LIGHTLAB_CORE_SOURCES EXCLUDE REGEX "/src/fast/")

add_library(lightlab_core STATIC ${LIGHTLAB_CORE_SOURCES})
add_library(lightlab::core ALIAS lightlab_core)
target_include_directories(lightlab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(lightlab_core PUBLIC glm::glm Threads::Threads
                                    PRIVATE nlohmann_json::nlohmann_json PkgConfig::STB)
# The presets: $LIGHTLAB_SCENES, else the installed ones next to the program (bin/ -> share/lightlab/
# scenes, as cmake/install.cmake lays them out), else the source tree's (a build-tree run).
if(NOT DEFINED LIGHTLAB_INSTALL_DATADIR)
  set(LIGHTLAB_INSTALL_DATADIR share/lightlab)
endif()
file(RELATIVE_PATH _scenes_from_bin /lightlab-prefix/bin /lightlab-prefix/${LIGHTLAB_INSTALL_DATADIR}/scenes)
target_compile_definitions(lightlab_core PRIVATE LIGHTLAB_SCENES_DIR="${LIGHTLAB_SCENES_DIR}"
                                                 LIGHTLAB_SCENES_FROM_BIN="${_scenes_from_bin}")
set_target_properties(lightlab_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Whoever links core compiles its headers as C++20, also a parent project that sets no standard.
target_compile_features(lightlab_core PUBLIC cxx_std_20)

if((NOT DEFINED LIGHTLAB_BUILD_FAST OR LIGHTLAB_BUILD_FAST) AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/fast/CMakeLists.txt)
  add_subdirectory(src/fast)
endif()
