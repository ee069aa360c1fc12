# Checkpoint files (write, read back bit-exact, keep-last-K, atomicity, refusals, restart on another
# rank count), the run guard (triggers, agreed stop requests) and the stop-signal handlers.
fsi_add_mpi_gtest(NAME checkpoint_test
                  SOURCES checkpoint_roundtrip_test.cpp checkpoint_rank_count_test.cpp
                          checkpoint_series_test.cpp checkpoint_refusal_test.cpp run_guard_test.cpp
                          restart_workflow_test.cpp
                  LIBS fsi_common_checkpoint fsi_common_parallel
                  RANKS 1 2 3
                  LABELS mpi)
target_include_directories(checkpoint_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                   ${PROJECT_SOURCE_DIR}/tests/parallel)

# Serial: forks a child that must die of the second signal.
fsi_add_gtest(NAME signal_escalation_test SOURCES signal_escalation_test.cpp
              LIBS fsi_common_checkpoint LABELS unit)
