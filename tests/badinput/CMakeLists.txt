# The bad-input catalogue: malformed configs and meshes run through the real programs, each a ctest
# "badinput.<case>" asserting the exit status and a message naming the problem. The cases are the
# lines of catalogue.txt; the data files are in cases/. See run_case.sh for what a case checks.
set(_cases_dir ${CMAKE_CURRENT_SOURCE_DIR}/cases)
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/catalogue.txt _lines ENCODING UTF-8)
set(_registered "")
foreach(_line IN LISTS _lines)
  if(_line MATCHES "^[ \t]*(#|$)")
    continue()
  endif()
  # name | program | ranks | exit status | message | arguments
  if(NOT _line MATCHES "^([^|]+)\\|([^|]+)\\|([^|]+)\\|([^|]+)\\|([^|]+)\\|(.*)$")
    message(FATAL_ERROR "tests/badinput/catalogue.txt: malformed line (expected 6 fields "
                        "separated by '|'): ${_line}")
  endif()
  foreach(_i RANGE 1 6)
    string(STRIP "${CMAKE_MATCH_${_i}}" _field${_i})
  endforeach()
  if(NOT _field2 MATCHES "^(fluid|solid|fsirun)$")
    message(FATAL_ERROR "tests/badinput/catalogue.txt: case ${_field1}: unknown program "
                        "'${_field2}' (expected fluid, solid or fsirun)")
  endif()
  if(_field2 STREQUAL "fsirun")
    # The launcher (scripts/fsirun, copied beside the programs): coupled scenes as users run them.
    # It starts both programs, so both must be built.
    set(_needs fluid solid)
    set(_program ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/fsirun)
  else()
    set(_needs ${_field2})
    set(_program $<TARGET_FILE:${_field2}>)
  endif()
  set(_missing "")
  foreach(_target IN LISTS _needs)
    if(NOT TARGET ${_target})
      list(APPEND _missing ${_target})
    endif()
  endforeach()
  if(_missing)
    # A program not built in this tree (its sources not there yet) cannot be tested: say so loudly
    # at configure time rather than failing the whole configure.
    message(WARNING "tests/badinput: case ${_field1} skipped: program(s) ${_missing} not built")
    continue()
  endif()
  if(_field1 IN_LIST _registered)
    message(FATAL_ERROR "tests/badinput/catalogue.txt: case ${_field1} is listed twice")
  endif()
  list(APPEND _registered ${_field1})
  string(REPLACE "@CASES@" "${_cases_dir}" _args "${_field6}")
  separate_arguments(_args UNIX_COMMAND "${_args}")
  add_test(NAME badinput.${_field1}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh ${_field1} ${_program}
                   ${_field3} ${_field4} "${_field5}" ${_args})
  set_tests_properties(badinput.${_field1} PROPERTIES LABELS "badinput" TIMEOUT 180
                       PROCESSORS ${_field3})
  fsi_set_mpi_env(badinput.${_field1})
endforeach()
