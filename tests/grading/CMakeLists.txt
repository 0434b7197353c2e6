# The graders (docs/grading.md) and the checks of the checks, all in ctest:
#   grading: solutions_full_score      tests/grade's engine on solutions/: 100 / 100
#   grading: stubs_score_zero          on the stubs: 0, each "not implemented yet", the grader does not fail
#   grading: wrong.*                   each deliberately wrong file loses points in its own exercise only,
#                                     with the hint that names its mistake
#   grading: correct.*                 alternative correct implementations keep every point
#   grading: adversarial.*             crash, hang, exit(0), abort, output flood, NaN, calls core, ...
#   grading: similarity.*              copies of core and of a solution flagged for the instructor (full
#                                     points all the same), an independent solution not flagged
#   grading: tests_grade_script        the tests/grade command end to end: results.json and JUnit XML
#   grading: forge_results_*           a submission cannot change the grade file
#   grading: stubs_match_solutions     stubs and solutions carry the same doc comments
#   grading: classroom_workflow_points the GitHub Classroom workflow gives the manifest's visible points
#   grading: export_handout            the handout has no solutions, no hidden checks, a workflow, and
#                                     no source of a graded formula (core prebuilt: selfcheck/handout_scan.sh)
#   grading: handout_builds            the handout builds lightlab, student mode and tests/grade against the
#                                     prebuilt core; its grader gives the solutions every visible point
#   grading: junit_schema              hostile output: JUnit valid against junit/ant-junit.xsd (xmllint)
#   grading: sandbox_closes_descriptors  no grader descriptor reaches a program, also without close_range
#   grading: gradescope_flow           run_autograder at emulated paths: a repository-shaped submission
#                                     scores 100; a curious one reads nothing of the hidden checks
# The submissions and what each must score are in submissions/expectations.json.
include(${CMAKE_CURRENT_SOURCE_DIR}/grader.cmake)

add_executable(lightlab_grading_check ${CMAKE_CURRENT_SOURCE_DIR}/selfcheck/grading_check.cpp)
target_link_libraries(lightlab_grading_check PRIVATE lightlab_grader)
add_dependencies(lightlab_grading_check lightlab_grade)

set(_config $<TARGET_FILE_DIR:lightlab_grade>/grader_config.json)
set(_cache ${PROJECT_BINARY_DIR}/grading-cache)
set(_check $<TARGET_FILE:lightlab_grading_check> --config ${_config} --cache ${_cache})
set(_solutions ${PROJECT_SOURCE_DIR}/solutions)

if(NOT EXISTS ${_solutions})
  # A student handout has no solutions/: nothing to check the checks with.
  return()
endif()

add_test(NAME "grading: solutions_full_score" COMMAND ${_check} ${_solutions} --expect-total 100 --expect-full)
set_tests_properties("grading: solutions_full_score" PROPERTIES FIXTURES_SETUP grading_cache TIMEOUT 300 LABELS grading)

add_test(NAME "grading: stubs_score_zero" COMMAND ${_check} ${PROJECT_SOURCE_DIR}/exercises --expect-all-zero
                                               --expect-message "not implemented yet")
set_tests_properties("grading: stubs_score_zero" PROPERTIES TIMEOUT 300 LABELS grading)

set(_expectations ${CMAKE_CURRENT_SOURCE_DIR}/submissions/expectations.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_expectations})
file(READ ${_expectations} _json)
string(JSON _count LENGTH "${_json}")
math(EXPR _last "${_count} - 1")
foreach(i RANGE ${_last})
  string(JSON _name GET "${_json}" ${i} name)
  string(JSON _file GET "${_json}" ${i} file)
  string(JSON _expect GET "${_json}" ${i} expect)
  set(_args ${_solutions} --replace ${CMAKE_CURRENT_SOURCE_DIR}/submissions/${_file} --time-limit 3)
  if(_expect STREQUAL "full")
    list(APPEND _args --expect-full)
  else()
    string(JSON _exercise GET "${_json}" ${i} exercise)
    string(JSON _message GET "${_json}" ${i} message)
    list(APPEND _args --expect-${_expect} ${_exercise} --expect-message ${_message})
    # "diagnosis": "required" (the message is the check's most likely diagnosis) or "none" (an
    # unrecognised mistake: every hint a fallback that says so).
    string(JSON _diagnosis ERROR_VARIABLE _no_diagnosis GET "${_json}" ${i} diagnosis)
    if(_diagnosis STREQUAL "required")
      list(APPEND _args --expect-diagnosis)
    elseif(_diagnosis STREQUAL "none")
      list(APPEND _args --expect-no-diagnosis)
    elseif(NOT _no_diagnosis)
      message(FATAL_ERROR "${_expectations}: ${_name}: diagnosis must be \"required\" or \"none\", not \"${_diagnosis}\"")
    endif()
  endif()
  add_test(NAME "grading: ${_name}" COMMAND ${_check} ${_args})
  set_tests_properties("grading: ${_name}" PROPERTIES FIXTURES_REQUIRED grading_cache TIMEOUT 120 LABELS grading)
endforeach()

# Copies of core or of a solution are flagged for the instructor, independent code is not.
include(${CMAKE_CURRENT_SOURCE_DIR}/similarity/similarity_tests.cmake)

# (The export test greps for a hidden seed and a line of the ex12 solution, split in two quoted halves
# so that this file itself does not match.)
# The tests/grade command (docs/grading.md), end to end, with this build's grader (no second build of core).
set(_out ${PROJECT_BINARY_DIR}/grading-out)
add_test(NAME "grading: tests_grade_script"
         COMMAND bash -c "rm -f '${_out}/results.json' '${_out}/junit.xml' && \
'${PROJECT_SOURCE_DIR}/tests/grade' '${_solutions}' --tools '$<TARGET_FILE_DIR:lightlab_grade>' --cache '${_cache}' \
--json '${_out}/results.json' --junit '${_out}/junit.xml' && \
'$<TARGET_FILE:lightlab_grading_check>' --check-json '${_out}/results.json' --check-junit '${_out}/junit.xml' --expect-total 100 && \
xmllint --noout --schema '${CMAKE_CURRENT_SOURCE_DIR}/junit/ant-junit.xsd' '${_out}/junit.xml'")
set_tests_properties("grading: tests_grade_script" PROPERTIES FIXTURES_REQUIRED grading_cache TIMEOUT 300 LABELS grading)

# Bytes no report may pass on (surrogates, U+FFFF, overlong forms, control characters): the JUnit
# file stays valid against the Ant schema, results.json valid JSON.
add_executable(lightlab_junit_hostile ${CMAKE_CURRENT_SOURCE_DIR}/junit/junit_hostile.cpp)
target_link_libraries(lightlab_junit_hostile PRIVATE lightlab_grader)
add_test(NAME "grading: junit_schema"
         COMMAND bash -c "'$<TARGET_FILE:lightlab_junit_hostile>' '${_out}/hostile.xml' '${_out}/hostile.json' && \
xmllint --noout --schema '${CMAKE_CURRENT_SOURCE_DIR}/junit/ant-junit.xsd' '${_out}/hostile.xml'")
set_tests_properties("grading: junit_schema" PROPERTIES TIMEOUT 60 LABELS grading)

# The sandbox's descriptor closing, also where close_range is missing (Linux < 5.9, emulated).
add_executable(lightlab_sandbox_fds_test ${CMAKE_CURRENT_SOURCE_DIR}/selfcheck/sandbox_fds_test.cpp)
target_link_libraries(lightlab_sandbox_fds_test PRIVATE lightlab_grader)
add_test(NAME "grading: sandbox_closes_descriptors" COMMAND lightlab_sandbox_fds_test)
set_tests_properties("grading: sandbox_closes_descriptors" PROPERTIES TIMEOUT 60 LABELS grading)

# The Gradescope flow at emulated /autograder paths: a repository-shaped submission scores 100, a
# curious one reads nothing of the hidden checks (selfcheck/gradescope_flow.sh; skipped unless root).
add_test(NAME "grading: gradescope_flow"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/selfcheck/gradescope_flow.sh ${LIGHTLAB_REPO_ROOT} $<TARGET_FILE_DIR:lightlab_grade>
                 $<TARGET_FILE:lightlab_grading_check> ${_out}/gradescope-flow)
set_tests_properties("grading: gradescope_flow" PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77 LABELS grading)

# Twice: as it runs (under root the program runs as nobody and cannot write the file at all), and with
# --no-privilege-drop, where only the order (results written last) and the process-group kill protect it.
foreach(variant default no_privilege_drop)
  set(_extra "")
  if(variant STREQUAL "no_privilege_drop")
    set(_extra "--no-privilege-drop")
  endif()
  add_test(NAME "grading: forge_results_${variant}"
           COMMAND bash -c "rm -f '${_out}/forged-${variant}.json' && \
'${PROJECT_SOURCE_DIR}/tests/grade' '${_solutions}' --replace '${CMAKE_CURRENT_SOURCE_DIR}/submissions/forge/ex12_match_exponent.cpp' \
--tools '$<TARGET_FILE_DIR:lightlab_grade>' --cache '${_cache}' --quiet ${_extra} \
--json '${_out}/forged-${variant}.json' --junit '${_out}/forged-${variant}.xml' && \
sleep 2 && '$<TARGET_FILE:lightlab_grading_check>' --check-json '${_out}/forged-${variant}.json' \
--check-junit '${_out}/forged-${variant}.xml' --expect-total 100")
  set_tests_properties("grading: forge_results_${variant}" PROPERTIES FIXTURES_REQUIRED grading_cache TIMEOUT 300 LABELS grading)
endforeach()

add_test(NAME "grading: stubs_match_solutions"
         COMMAND $<TARGET_FILE:lightlab_grading_check> --config ${_config} --compare-docs ${PROJECT_SOURCE_DIR}/exercises ${_solutions})
set_tests_properties("grading: stubs_match_solutions" PROPERTIES TIMEOUT 60 LABELS grading)

add_test(NAME "grading: classroom_workflow_points"
         COMMAND $<TARGET_FILE:lightlab_grading_check> --config ${_config}
                 --check-classroom ${CMAKE_CURRENT_SOURCE_DIR}/platforms/github-classroom/classroom.yml)
set_tests_properties("grading: classroom_workflow_points" PROPERTIES TIMEOUT 60 LABELS grading)

set(_handout ${_out}/handout)
# The default handout ships core prebuilt (docs/grading.md#the-handout-without-core-source): this
# build's libraries (--core-libs, no second build of core), then scanned for formula sources and built.
add_test(NAME "grading: export_handout"
         COMMAND bash -c "rm -rf '${_handout}' && '${CMAKE_CURRENT_SOURCE_DIR}/export-handout' '${_handout}' \
--core-libs '$<TARGET_FILE_DIR:lightlab_core>' && \
test -f '${_handout}/exercises/ex01_lambert.cpp' && test -f '${_handout}/tests/grade' && \
test -f '${_handout}/.github/workflows/classroom.yml' && test ! -e '${_handout}/solutions' && \
test ! -e '${_handout}/tests/grading/hidden' && test ! -e '${_handout}/tests/grading/submissions' && \
! grep -rlq -e '51ED''5EED' -e 'std::log(std::cos(half''Width' '${_handout}' && \
grep -q 'tests/grade --only ex04' '${_handout}/README.md' && \
! grep -q -e 'solutions/' -e 'make-autograder-zip' -e 'lightlab bench' -e 'export-handout' '${_handout}/README.md' && \
echo 'the handout is complete, holds neither the hidden seeds nor the solutions, and has the students README' && \
bash '${CMAKE_CURRENT_SOURCE_DIR}/selfcheck/handout_scan.sh' '${_handout}' '$<TARGET_FILE:lightlab_grading_check>' '${_config}'")
set_tests_properties("grading: export_handout" PROPERTIES TIMEOUT 120 LABELS grading FIXTURES_SETUP handout_export)
# The exported handout builds the program, student mode and its grader against the prebuilt core and
# grades the solutions with every visible point (compiles the lab's headless part and the grader).
# Not in a sanitizer build: the handout is built as students build it, without the sanitizers, and
# cannot link this build's instrumented core libraries (the Release build runs it).
if(NOT LIGHTLAB_SANITIZE)
  add_test(NAME "grading: handout_builds"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/selfcheck/handout_builds.sh ${_handout} ${_solutions} ${_out}/handout-build)
  set_tests_properties("grading: handout_builds" PROPERTIES TIMEOUT 1800 LABELS grading FIXTURES_REQUIRED handout_export)
endif()

# Student mode's bridge with four sets of exercise files (student_mode/student_mode_tests.cpp, compiled
# once; each program links a one-line file naming its set).
if(TARGET lightlab_student_bridge)
  add_library(lightlab_student_mode_tests_common OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/student_mode/student_mode_tests.cpp)
  target_link_libraries(lightlab_student_mode_tests_common PRIVATE lightlab_student_bridge Catch2::Catch2)
  # Scenes with spectra besides the presets (student_mode/scenes/): ex14 where the model integrates colours.
  target_compile_definitions(lightlab_student_mode_tests_common
                             PRIVATE LIGHTLAB_STUDENT_MODE_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/student_mode/scenes")
  file(READ ${LIGHTLAB_REPO_ROOT}/exercises/manifest.json _manifest_json)
  string(JSON _count LENGTH "${_manifest_json}" exercises)
  math(EXPR _last "${_count} - 1")
  foreach(set solutions stubs wrong-ex04 wrong-ex14)
    set(_files "")
    foreach(i RANGE ${_last})
      string(JSON _file GET "${_manifest_json}" exercises ${i} file)
      if(set STREQUAL "stubs")
        list(APPEND _files ${PROJECT_SOURCE_DIR}/exercises/${_file})
      elseif(set STREQUAL "wrong-ex04" AND _file STREQUAL "ex04_phong_specular.cpp")
        list(APPEND _files ${CMAKE_CURRENT_SOURCE_DIR}/submissions/wrong/ex04_specular_from_behind/${_file})
      elseif(set STREQUAL "wrong-ex14" AND _file STREQUAL "ex14_spectral_colour.cpp")
        list(APPEND _files ${CMAKE_CURRENT_SOURCE_DIR}/submissions/wrong/ex14_transposed_matrix/${_file})
      else()
        list(APPEND _files ${_solutions}/${_file})
      endif()
    endforeach()
    string(REPLACE "-" "_" _target lightlab_student_mode_tests_${set})
    add_library(${_target}_exercises OBJECT ${_files})
    target_link_libraries(${_target}_exercises PRIVATE lightlab_exercise_headers)
    target_compile_options(${_target}_exercises PRIVATE -Wno-unused-parameter)
    set(_set_file ${CMAKE_CURRENT_BINARY_DIR}/student_set_${_target}.cpp)
    file(WRITE ${_set_file}.tmp "extern const char* const kLightlabStudentSet;\nconst char* const kLightlabStudentSet = \"${set}\";\n")
    file(COPY_FILE ${_set_file}.tmp ${_set_file} ONLY_IF_DIFFERENT)
    add_executable(${_target} ${_set_file} $<TARGET_OBJECTS:lightlab_student_mode_tests_common> $<TARGET_OBJECTS:${_target}_exercises>)
    target_link_libraries(${_target} PRIVATE lightlab_student_bridge lightlab_catch_main)
    catch_discover_tests(${_target} TEST_PREFIX "student mode ${set}: " PROPERTIES LABELS grading)
  endforeach()
endif()
