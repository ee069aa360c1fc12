# Coupling-only tests: fake fields and forces, no physics.
#
#  coupler_unit           serial: protocol encoding, settings hash, handshake comparison, address
#                         files.
#  coupler_locator.npN    point location and the ownership rule on 1-4 ranks, no transport.
#  coupler_split.fNsM     one MPI job split into N fluid + M solid ranks; every test body runs over
#                         the three transports (intercommunicator by split, MPI port, TCP socket).
#  coupler_programs.*     the real multi-program set-ups (MPMD, two mpirun jobs through a port or a
#                         socket, a solid without MPI, partner killed mid-exchange or in the middle
#                         of a message's transfer): run_programs.sh.
set(_coupler_private ${CMAKE_CURRENT_SOURCE_DIR}/../../coupler/src)

fsi_add_gtest(NAME coupler_unit
  SOURCES protocol_test.cpp settings_test.cpp address_file_test.cpp
  LIBS fsi::coupler
  LABELS unit coupling)
target_include_directories(coupler_unit PRIVATE ${_coupler_private})

fsi_add_mpi_gtest(NAME coupler_locator SOURCES locator_test.cpp
  LIBS fsi::coupler RANKS 1 2 3 4 LABELS mpi coupling)
target_include_directories(coupler_locator PRIVATE ${_coupler_private})

add_executable(coupler_split coupling_split_test.cpp coupling_consistency_test.cpp
               coupling_harness.cpp)
target_link_libraries(coupler_split PRIVATE fsi::coupler fsi_gtest_mpi_main)
target_include_directories(coupler_split PRIVATE ${_coupler_private})
set_target_properties(coupler_split PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
# (fluid ranks, solid ranks): 1-4 fluid, 1-2 solid. Each job runs one group of tests (a few
# seconds each): the transport-independent checks, then the shared bodies once per transport.
set(_groups consistency split mpi_port socket)
set(_filter_consistency "CouplingConsistency.*")
set(_filter_split "Transports/Coupling.*/split")
set(_filter_mpi_port "Transports/Coupling.*/mpi_port")
set(_filter_socket "Transports/Coupling.*/socket")
foreach(pair IN ITEMS "1;1" "2;1" "3;1" "4;1" "1;2" "2;2" "4;2")
  list(GET pair 0 nf)
  list(GET pair 1 ns)
  math(EXPR np "${nf} + ${ns}")
  foreach(group IN LISTS _groups)
    set(name coupler_split.f${nf}s${ns}.${group})
    add_test(NAME ${name}
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe
                     ${MPIEXEC_PREFLAGS} $<TARGET_FILE:coupler_split> ${MPIEXEC_POSTFLAGS}
                     --gtest_filter=${_filter_${group}}
             WORKING_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
    set_tests_properties(${name} PROPERTIES LABELS "mpi;coupling" TIMEOUT 120 PROCESSORS ${np}
      ENVIRONMENT "${FSI_MPI_TEST_ENV};FSI_SOURCE_DIR=${PROJECT_SOURCE_DIR};FSI_BINARY_DIR=${PROJECT_BINARY_DIR};FSI_COUPLER_FLUID_RANKS=${nf};FSI_COUPLER_SOLID_RANKS=${ns}")
    fsi_fail_if_no_gtest_ran(${name})
  endforeach()
endforeach()

# Program-level tests: two programs for real (run_programs.sh lists the cases).
foreach(case IN ITEMS transports solid-ranks prescribed killed-mpmd killed-mid-message-mpmd
                      exits-mpmd killed-port exits-port killed-socket exits-socket aborts-socket
                      hangs-socket partner-never-joins-mpmd no-partner-mpmd stale-port)
  set(name coupler_programs.${case})
  add_test(NAME ${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_programs.sh ${case}
                   $<TARGET_FILE_DIR:fakefluid> ${CMAKE_CURRENT_BINARY_DIR}/programs/${case}
                   ${CMAKE_CURRENT_SOURCE_DIR}/data)
  set_tests_properties(${name} PROPERTIES LABELS "mpi;coupling" TIMEOUT 120 PROCESSORS 3)
  fsi_set_mpi_env(${name})
endforeach()

# The worked example of docs/coupling-protocol.md: the fluid with the outside solid spring-body.
add_test(NAME coupler_programs.spring-cylinder-socket
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/spring_cylinder_socket.sh $<TARGET_FILE_DIR:fluid>
                 ${PROJECT_SOURCE_DIR}/configs/spring-cylinder-socket
                 ${CMAKE_CURRENT_BINARY_DIR}/programs/spring-cylinder-socket)
set_tests_properties(coupler_programs.spring-cylinder-socket PROPERTIES LABELS "mpi;coupling"
                     TIMEOUT 60 PROCESSORS 2)
fsi_set_mpi_env(coupler_programs.spring-cylinder-socket)

# The 3D force path from a tet10 solid (nodal and quadrature-point coupling) to a tet4 fluid: the
# total force is conserved on 1 and 2 fluid ranks (spreading_3d_test.cpp).
add_executable(coupler_spreading_3d spreading_3d_test.cpp coupling_harness.cpp)
target_link_libraries(coupler_spreading_3d PRIVATE fsi::coupler
                      fsi_solid_test_support fsi_gtest_mpi_main)
target_include_directories(coupler_spreading_3d PRIVATE ${_coupler_private})
set_target_properties(coupler_spreading_3d PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${PROJECT_BINARY_DIR}/tests)
foreach(nf IN ITEMS 1 2)
  set(name coupler_spreading_3d.f${nf}s1)
  math(EXPR np "${nf} + 1")
  add_test(NAME ${name}
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe
                   ${MPIEXEC_PREFLAGS} $<TARGET_FILE:coupler_spreading_3d> ${MPIEXEC_POSTFLAGS}
           WORKING_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  set_tests_properties(${name} PROPERTIES LABELS "mpi;coupling" TIMEOUT 120 PROCESSORS ${np}
    ENVIRONMENT "${FSI_MPI_TEST_ENV};FSI_SOURCE_DIR=${PROJECT_SOURCE_DIR};FSI_BINARY_DIR=${PROJECT_BINARY_DIR};FSI_COUPLER_FLUID_RANKS=${nf};FSI_COUPLER_SOLID_RANKS=1")
  fsi_fail_if_no_gtest_ran(${name})
endforeach()
