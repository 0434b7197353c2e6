# `cmake --install BUILD [--prefix DIR]`: the program and what it reads at run time.
#   bin/lightlab
#   share/lightlab/scenes/    the lecture presets (core/src/presets.cpp finds them from bin/)
#   share/lightlab/data/      the IES files the presets cite as ../data/ies/... (relative to a scene)
#   share/lightlab/README.md, share/lightlab/docs/   the guides (README.md links docs/)
# tests/architecture/install_test.sh installs to a scratch prefix and runs the installed copy.
install(TARGETS lightlab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes/ DESTINATION ${LIGHTLAB_INSTALL_DATADIR}/scenes)
if(EXISTS ${PROJECT_SOURCE_DIR}/data)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION ${LIGHTLAB_INSTALL_DATADIR}/data)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/docs)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${LIGHTLAB_INSTALL_DATADIR}/docs)
endif()
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${LIGHTLAB_INSTALL_DATADIR})
