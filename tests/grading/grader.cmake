# The grader's targets, shared by the course build (tests/grading/CMakeLists.txt) and the grader's
# own small build (standalone/CMakeLists.txt, what tests/grade configures when run on its own).
#
#   lightlab_grading_harness          main loop of every exercise program (no core)
#   lightlab_grading_adapter_exNN     per exercise: unpack a case, call the student's function (no core)
#   lightlab_grader                   the checks (with core's reference), building, running, reports
#   lightlab_grade                    the program; grader_config.json is written next to it
#
# Needs: glm::glm, nlohmann_json::nlohmann_json, lightlab::core, Threads::Threads, LIGHTLAB_REPO_ROOT.
if(NOT DEFINED LIGHTLAB_REPO_ROOT)
  set(LIGHTLAB_REPO_ROOT ${PROJECT_SOURCE_DIR})
endif()
set(LIGHTLAB_GRADING_DIR ${CMAKE_CURRENT_LIST_DIR})
set(LIGHTLAB_EXERCISE_INCLUDE_DIR ${LIGHTLAB_REPO_ROOT}/exercises/include)

# The exercise ids, from the manifest (the one list of exercises).
set(_manifest ${LIGHTLAB_REPO_ROOT}/exercises/manifest.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_manifest})
file(READ ${_manifest} _manifest_json)
string(JSON _count LENGTH "${_manifest_json}" exercises)
math(EXPR _last "${_count} - 1")
set(LIGHTLAB_EXERCISE_IDS "")
foreach(i RANGE ${_last})
  string(JSON _id GET "${_manifest_json}" exercises ${i} id)
  list(APPEND LIGHTLAB_EXERCISE_IDS ${_id})
endforeach()

# --- The exercise programs' side: no core, no sanitizer (the student's object is linked by the plain
# compiler driver), position-independent (the driver links PIE executables).
add_library(lightlab_grading_harness STATIC ${LIGHTLAB_GRADING_DIR}/harness/harness_main.cpp)
target_include_directories(lightlab_grading_harness PUBLIC ${LIGHTLAB_GRADING_DIR}/harness ${LIGHTLAB_GRADING_DIR}/protocol
                                                           ${LIGHTLAB_EXERCISE_INCLUDE_DIR})
target_link_libraries(lightlab_grading_harness PUBLIC glm::glm)
set(_harness_targets lightlab_grading_harness)
foreach(id ${LIGHTLAB_EXERCISE_IDS})
  if(NOT EXISTS ${LIGHTLAB_GRADING_DIR}/harness/adapters/${id}.cpp)
    message(FATAL_ERROR "${_manifest}: exercise ${id} has no adapter harness/adapters/${id}.cpp")
  endif()
  add_library(lightlab_grading_adapter_${id} STATIC ${LIGHTLAB_GRADING_DIR}/harness/adapters/${id}.cpp)
  target_link_libraries(lightlab_grading_adapter_${id} PRIVATE lightlab_grading_harness)
  list(APPEND _harness_targets lightlab_grading_adapter_${id})
endforeach()
foreach(t ${_harness_targets})
  set_target_properties(${t} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  if(LIGHTLAB_SANITIZE)
    target_compile_options(${t} PRIVATE -fno-sanitize=all)
  endif()
endforeach()

# --- The grader: checks against core's reference, building, sandboxed runs, reports.
file(GLOB _grader_sources CONFIGURE_DEPENDS ${LIGHTLAB_GRADING_DIR}/grader/src/*.cpp ${LIGHTLAB_GRADING_DIR}/grader/checks/*.cpp)
list(FILTER _grader_sources EXCLUDE REGEX "/(grade_main|no_hidden_checks)\\.cpp$")
# The hidden checks are in the course repository only; a student handout has no hidden/ folder.
if(EXISTS ${LIGHTLAB_GRADING_DIR}/hidden/hidden_checks.cpp)
  list(APPEND _grader_sources ${LIGHTLAB_GRADING_DIR}/hidden/hidden_checks.cpp)
else()
  list(APPEND _grader_sources ${LIGHTLAB_GRADING_DIR}/grader/src/no_hidden_checks.cpp)
endif()
# The similarity check (docs/grading.md#similarity) is part of the grader.
list(APPEND _grader_sources ${LIGHTLAB_GRADING_DIR}/similarity/cpp_tokens.cpp ${LIGHTLAB_GRADING_DIR}/similarity/similarity.cpp)
add_library(lightlab_grader STATIC ${_grader_sources})
target_include_directories(lightlab_grader PUBLIC ${LIGHTLAB_GRADING_DIR}/grader/include ${LIGHTLAB_GRADING_DIR}/similarity
                                           PRIVATE ${LIGHTLAB_GRADING_DIR}/protocol ${LIGHTLAB_EXERCISE_INCLUDE_DIR})
target_link_libraries(lightlab_grader PUBLIC lightlab::core glm::glm nlohmann_json::nlohmann_json Threads::Threads)

add_executable(lightlab_grade ${LIGHTLAB_GRADING_DIR}/grader/src/grade_main.cpp)
target_link_libraries(lightlab_grade PRIVATE lightlab_grader)
add_dependencies(lightlab_grade ${_harness_targets})

# How the grader compiles a submission: the exercise headers and GLM only, C++20, warnings on.
set(_flags "\"-std=c++20\", \"-O1\", \"-Wall\", \"-Wextra\", \"-Wno-unused-parameter\", \"-fdiagnostics-color=never\"")
get_target_property(_glm_includes glm::glm INTERFACE_INCLUDE_DIRECTORIES)
if(_glm_includes)
  foreach(dir ${_glm_includes})
    if(NOT dir STREQUAL "/usr/include")
      string(APPEND _flags ", \"-isystem\", \"${dir}\"")
    endif()
  endforeach()
endif()
set(_adapters "")
foreach(id ${LIGHTLAB_EXERCISE_IDS})
  if(_adapters)
    string(APPEND _adapters ",\n")
  endif()
  string(APPEND _adapters "    \"${id}\": \"$<TARGET_FILE:lightlab_grading_adapter_${id}>\"")
endforeach()
if(CMAKE_NM)
  set(_nm ${CMAKE_NM})
else()
  set(_nm nm)
endif()
file(GENERATE OUTPUT "$<TARGET_FILE_DIR:lightlab_grade>/grader_config.json" CONTENT "{
  \"repo_root\": \"${LIGHTLAB_REPO_ROOT}\",
  \"manifest\": \"${_manifest}\",
  \"exercise_include_dir\": \"${LIGHTLAB_EXERCISE_INCLUDE_DIR}\",
  \"compiler\": \"${CMAKE_CXX_COMPILER}\",
  \"compile_flags\": [${_flags}],
  \"link_flags\": [\"-lm\"],
  \"harness_library\": \"$<TARGET_FILE:lightlab_grading_harness>\",
  \"harness_adapters\": {
${_adapters}
  },
  \"nm\": \"${_nm}\"
}
")
