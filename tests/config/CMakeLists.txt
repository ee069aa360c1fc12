# Config layer and whole report lines on stderr (the command line, run directory, timers and
# progress are tested in tests/run).
# Serial tests carry the label unit; the ones that need MPI run on 1 and 2 ranks (labels unit, mpi).
fsi_add_gtest(NAME config_rules SOURCES test_config_rules.cpp LIBS fsi_common_config LABELS unit)
fsi_add_gtest(NAME config_overrides SOURCES test_config_overrides.cpp LIBS fsi_common_config
              LABELS unit)
fsi_add_gtest(NAME config_resolved_and_reference SOURCES test_config_resolved_and_reference.cpp
              LIBS fsi_common_config LABELS unit)
fsi_add_gtest(NAME stderr_line SOURCES test_stderr_line.cpp LIBS fsi_common_util LABELS unit)
fsi_add_gtest(NAME program_exit SOURCES test_program_exit.cpp LIBS fsi_common_util LABELS unit)

# ---- The config reference, docs/config.md ------------------------------------------------------
# Each program adds itself, in its own CMakeLists.txt after add_executable():
#     set_property(GLOBAL APPEND PROPERTY FSI_CONFIG_REFERENCE_PROGRAMS fluid)
# and prints its section for `--print-config-reference` (config::reference_markdown). The sections
# are concatenated in registration order. Until a real program registers, the example program
# stands in so that the mechanism stays tested.
#   cmake --build <build> --target update_config_reference    rewrites docs/config.md
#   ctest -R config_reference_uptodate                          fails when docs/config.md is stale
add_executable(config_reference_example config_reference_example.cpp)
target_link_libraries(config_reference_example PRIVATE fsi_common_config fsi_common_run)
set_target_properties(config_reference_example PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                          ${PROJECT_BINARY_DIR}/tests)

set(FSI_CONFIG_REFERENCE_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/generate_config_reference.cmake)
# Read at test/build time; written at generate time by fsi_config_reference_finalize().
set(FSI_CONFIG_REFERENCE_PROGRAMS_FILE ${PROJECT_BINARY_DIR}/tests/config/reference_programs.txt)

# Runs once every CMakeLists.txt has been read (deferred to the top-level directory, so it sees
# programs defined anywhere, and only variables of that scope: hence the path spelled again here).
function(fsi_config_reference_finalize)
  set(programs_file ${PROJECT_BINARY_DIR}/tests/config/reference_programs.txt)
  get_property(programs GLOBAL PROPERTY FSI_CONFIG_REFERENCE_PROGRAMS)
  if(NOT programs)
    set(programs config_reference_example)
  endif()
  set(lines "")
  foreach(program IN LISTS programs)
    string(APPEND lines "$<TARGET_FILE:${program}>\n")
  endforeach()
  file(GENERATE OUTPUT ${programs_file} CONTENT "${lines}")
  add_dependencies(update_config_reference ${programs})
endfunction()

add_custom_target(update_config_reference
  COMMAND ${CMAKE_COMMAND} -E env ${FSI_MPI_TEST_ENV}
          ${CMAKE_COMMAND} -DPROGRAMS_FILE=${FSI_CONFIG_REFERENCE_PROGRAMS_FILE}
          -DOUTPUT=${PROJECT_SOURCE_DIR}/docs/config.md -P ${FSI_CONFIG_REFERENCE_SCRIPT}
  COMMENT "Regenerating docs/config.md from the config readers" VERBATIM)
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL fsi_config_reference_finalize)

add_test(NAME config_reference_uptodate
         COMMAND ${CMAKE_COMMAND} -DPROGRAMS_FILE=${FSI_CONFIG_REFERENCE_PROGRAMS_FILE}
                 -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/config.md
                 -DCOMPARE_WITH=${PROJECT_SOURCE_DIR}/docs/config.md
                 "-DREGENERATE=cmake --build ${PROJECT_BINARY_DIR} --target update_config_reference"
                 -P ${FSI_CONFIG_REFERENCE_SCRIPT})
set_tests_properties(config_reference_uptodate PROPERTIES LABELS unit)
fsi_set_mpi_env(config_reference_uptodate)

# ---- The example program end to end: exit status, message on error, files written --------------
set(_example $<TARGET_FILE:config_reference_example>)
set(_example_config ${CMAKE_CURRENT_SOURCE_DIR}/example/fluid.yaml)
set(_example_out ${CMAKE_CURRENT_BINARY_DIR}/example_out)
set(_expect ${CMAKE_CURRENT_SOURCE_DIR}/expect_program.cmake)
add_test(NAME config_program_runs
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_example};${_example_config};--output;${_example_out};--force"
                 -DEXPECT_STATUS=0 "-DEXPECT_OUTPUT=timings:"
                 -DEXPECT_FILE=${_example_out}/config.resolved.yaml -P ${_expect})
add_test(NAME config_program_reports_user_error
         COMMAND ${CMAKE_COMMAND}
                 "-DCOMMAND=${_example};${_example_config};--set;time.dt=-1;--output;${_example_out}"
                 -DEXPECT_STATUS=1
                 "-DEXPECT_OUTPUT=error: --set time.dt=-1: time.dt must be > 0 \\(got -1\\)"
                 -P ${_expect})
add_test(NAME config_program_reports_bad_option
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${_example};${_example_config};--froce"
                 -DEXPECT_STATUS=1
                 "-DEXPECT_OUTPUT=unknown option '--froce' \\(did you mean '--force'\\?\\)"
                 -P ${_expect})
foreach(_test config_program_runs config_program_reports_user_error config_program_reports_bad_option)
  set_tests_properties(${_test} PROPERTIES LABELS unit)
  fsi_set_mpi_env(${_test})
endforeach()
