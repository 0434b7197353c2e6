# The similarity check's own tests (docs/grading.md#similarity), one per entry of
# submissions/similarity.json: each submission is correct and keeps every point; "copy_of" names the
# reference file the check must flag it as a copy of, or is empty for an independent submission that
# must not be flagged at all. Needs _check, _solutions and the grading_cache fixture of
# tests/grading/CMakeLists.txt.
set(_similarity ${CMAKE_CURRENT_SOURCE_DIR}/submissions/similarity.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_similarity})
file(READ ${_similarity} _json)
string(JSON _count LENGTH "${_json}")
math(EXPR _last "${_count} - 1")
foreach(i RANGE ${_last})
  string(JSON _name GET "${_json}" ${i} name)
  string(JSON _file GET "${_json}" ${i} file)
  string(JSON _exercise GET "${_json}" ${i} exercise)
  string(JSON _copy_of GET "${_json}" ${i} copy_of)
  set(_args ${_solutions} --replace ${CMAKE_CURRENT_SOURCE_DIR}/submissions/${_file} --time-limit 3 --expect-full)
  if(_copy_of STREQUAL "")
    list(APPEND _args --expect-no-copies ${_exercise})
  else()
    list(APPEND _args --expect-copy ${_exercise} ${_copy_of})
  endif()
  add_test(NAME "grading: ${_name}" COMMAND ${_check} ${_args})
  set_tests_properties("grading: ${_name}" PROPERTIES FIXTURES_REQUIRED grading_cache TIMEOUT 120 LABELS grading)
endforeach()
