# The run of a program (common/src/run): command line, run directory, timers, progress. Serial
# tests carry the label unit; the ones that need MPI run on 1 and 2 ranks (labels unit, mpi).
fsi_add_gtest(NAME run_cli SOURCES test_cli.cpp LIBS fsi_common_run LABELS unit)
fsi_add_mpi_gtest(NAME run_progress SOURCES test_progress.cpp LIBS fsi_common_run RANKS 1
                  LABELS unit)
fsi_add_mpi_gtest(NAME run_timer SOURCES test_timer.cpp LIBS fsi_common_run RANKS 1 2
                  LABELS unit mpi)
fsi_add_mpi_gtest(NAME run_directory SOURCES test_run_directory.cpp LIBS fsi_common_run
                  RANKS 1 2 LABELS unit mpi)
