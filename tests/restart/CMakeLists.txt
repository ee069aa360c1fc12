# Checkpoint, restart and stop of the real programs (docs/operations.md): restart_tests.sh
# runs fluid, solid and coupled fsi-tiny jobs (through build/bin/fsirun) and compares their
# checkpoints with h5diff (hdf5-tools).
if(NOT TARGET fluid OR NOT TARGET solid)
  message(WARNING "tests/restart: the fluid or solid program is not built; restart tests skipped")
  return()
endif()
set(_script ${CMAKE_CURRENT_SOURCE_DIR}/restart_tests.sh)

# name | script arguments (the rank count is appended per case) | labels | processors
set(_cases)
foreach(np 1 2)
  list(APPEND _cases
       "fluid_restart.np${np}|fluid ${np}|mpi|${np}"
       "solid_restart.np${np}|solid ${np}|mpi|${np}"
       "fluid_stop_sigterm.np${np}|stop ${np} fluid TERM|mpi|${np}"
       "fluid_checkpoint_by_wall_time.np${np}|fluid_wall ${np}|mpi|${np}"
       "fsi_restart.step20.np${np}|fsi ${np} 20|coupling,regression|2"
       "fsi_stop_sigterm_fluid.np${np}|fsi_stop ${np} fluid|coupling|2"
       "fsi_stop_sigterm_solid.np${np}|fsi_stop ${np} solid|coupling|2")
endforeach()
list(APPEND _cases "fluid_stop_sigint.np1|stop 1 fluid INT|mpi|1"
     "solid_stop_sigterm.np1|stop 1 solid TERM|mpi|1" "solid_stop_sigint.np2|stop 2 solid INT|mpi|2"
     "fsi_stop_sigterm_launcher.np1|fsi_stop 1 launcher|coupling|2"
     "fsi_kill_solid.np1|fsi_kill 1|coupling|2"
     "fsi_restart.step20.np1_to_np2|fsi 1 20 2|coupling|3"
     # mpirun would take 2 x 20 s to end the survivor: the process watch must do it.
     "fsi_kill_solid_patient_mpirun.np1|fsi_kill 1 solid 20|coupling|2"
     "fsi_kill_fluid_patient_mpirun.np2|fsi_kill 2 fluid 20|coupling|3")

foreach(_case IN LISTS _cases)
  string(REPLACE "|" ";" _parts "${_case}")
  list(GET _parts 0 _name)
  list(GET _parts 1 _args)
  list(GET _parts 2 _labels)
  list(GET _parts 3 _procs)
  separate_arguments(_args)
  string(REPLACE "," ";" _labels "${_labels}")
  add_test(NAME ${_name} COMMAND bash ${_script} ${_args})
  fsi_set_mpi_env(${_name})
  set_tests_properties(${_name} PROPERTIES LABELS "${_labels}" PROCESSORS ${_procs} TIMEOUT 120)
endforeach()
# fsirun (build/bin) is configured by tests/fsi (scripts/CMakeLists.txt).

# The stop agreement's guard against a vanished partner (serial, forks its children).
fsi_add_gtest(NAME stop_watchdog_test SOURCES stop_watchdog_test.cpp LIBS fsi::coupler
              LABELS unit)
