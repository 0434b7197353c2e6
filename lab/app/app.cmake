# The lab's UI stack (see docs/lab.md): SFML 2.5 window, Dear ImGui 1.86 with its OpenGL3 renderer,
# our own SFML-to-ImGui input adapter (ui/imgui_sfml_adapter.cpp). Included by lab/CMakeLists.txt.
find_package(SFML 2.5 REQUIRED COMPONENTS graphics window system)
find_package(OpenGL REQUIRED)
find_package(X11 REQUIRED)   # ui/x_display.cpp: is there a display before SFML (which aborts without one) opens it
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)   # -limgui -lstb (ImGui's font code needs stb)

target_link_libraries(lightlab_app PUBLIC PkgConfig::IMGUI sfml-graphics sfml-window sfml-system
                                          OpenGL::GL X11::X11 nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
# ImGui draws text with this font when it exists (Greek letters, ∘, Σ, umlauts); else its built-in one.
target_compile_definitions(lightlab_app PRIVATE
  LIGHTLAB_FONT_DIRS="/usr/share/fonts/truetype/dejavu:/usr/share/fonts/TTF:/usr/local/share/fonts")
