# Test registration.
#
#   fsi_add_gtest(NAME n SOURCES a.cpp ... [LIBS ...] [LABELS unit ...])
#       one serial GoogleTest binary, registered as one ctest test "n".
#   fsi_add_mpi_gtest(NAME n SOURCES ... [LIBS ...] RANKS 1 2 4 [LABELS mpi ...])
#       one binary, registered as "n.np1", "n.np2", ... each launched through MPIEXEC_EXECUTABLE
#       with exactly that many ranks. The binary links fsi_gtest_mpi_main: rank 0 reports, a fatal
#       failure on any rank aborts the whole job (no hang), non-fatal failures are gathered to rank 0.
#
# The Open MPI run-as-root and loopback-only environment is set on each test, never globally.

find_package(GTest REQUIRED)

set(FSI_MPI_TEST_ENV
    OMPI_ALLOW_RUN_AS_ROOT=1
    OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
    OMPI_MCA_oob_tcp_if_include=lo
    OMPI_MCA_btl_tcp_if_include=lo
    OMPI_MCA_btl=self,vader,tcp
    OMPI_MCA_rmaps_base_oversubscribe=1
    OMPI_MCA_hwloc_base_binding_policy=none)

function(fsi_add_gtest)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  set_target_properties(${T_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  add_test(NAME ${T_NAME} COMMAND ${T_NAME} WORKING_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
                       ENVIRONMENT "FSI_SOURCE_DIR=${PROJECT_SOURCE_DIR};FSI_BINARY_DIR=${PROJECT_BINARY_DIR}")
  fsi_fail_if_no_gtest_ran(${T_NAME})
endfunction()

function(fsi_add_mpi_gtest)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS;RANKS" ${ARGN})
  if(NOT T_RANKS)
    message(FATAL_ERROR "fsi_add_mpi_gtest(${T_NAME}): RANKS is required")
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} fsi_gtest_mpi_main)
  set_target_properties(${T_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  foreach(np IN LISTS T_RANKS)
    add_test(NAME ${T_NAME}.np${np}
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe
                     ${MPIEXEC_PREFLAGS} $<TARGET_FILE:${T_NAME}> ${MPIEXEC_POSTFLAGS}
             WORKING_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
    set_tests_properties(${T_NAME}.np${np} PROPERTIES
      LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT} PROCESSORS ${np}
      ENVIRONMENT "${FSI_MPI_TEST_ENV};FSI_SOURCE_DIR=${PROJECT_SOURCE_DIR};FSI_BINARY_DIR=${PROJECT_BINARY_DIR}")
    fsi_fail_if_no_gtest_ran(${T_NAME}.np${np})
  endforeach()
endfunction()

# GoogleTest exits 0 when a --gtest_filter matches nothing (a renamed TEST), and Debian 12's 1.12
# has no --gtest_fail_if_no_tests: a test whose binary ran no test case fails on the summary line
# that says so. Every GoogleTest registration calls this.
set(FSI_GTEST_RAN_NOTHING "\\[==========\\] 0 tests from")
function(fsi_fail_if_no_gtest_ran test_name)
  set_property(TEST ${test_name} APPEND PROPERTY FAIL_REGULAR_EXPRESSION "${FSI_GTEST_RAN_NOTHING}")
endfunction()

# Environment for tests that launch mpirun themselves (program-level tests).
function(fsi_set_mpi_env test_name)
  set_property(TEST ${test_name} APPEND PROPERTY ENVIRONMENT
               "${FSI_MPI_TEST_ENV};FSI_SOURCE_DIR=${PROJECT_SOURCE_DIR};FSI_BINARY_DIR=${PROJECT_BINARY_DIR};MPIEXEC=${MPIEXEC_EXECUTABLE}")
endfunction()
