# Config layer, command line, run directory, timers, progress.
# Serial tests carry the label unit; the ones that need MPI run on 1 and 2 ranks (labels unit, mpi).
fsi_add_gtest(NAME config_rules SOURCES test_config_rules.cpp LIBS fsi_common_config LABELS unit)
fsi_add_gtest(NAME config_overrides SOURCES test_config_overrides.cpp LIBS fsi_common_config
              LABELS unit)
fsi_add_gtest(NAME config_resolved_and_reference SOURCES test_config_resolved_and_reference.cpp
              LIBS fsi_common_config LABELS unit)
fsi_add_gtest(NAME config_cli SOURCES test_cli.cpp LIBS fsi_common_config LABELS unit)
fsi_add_mpi_gtest(NAME config_progress SOURCES test_progress.cpp LIBS fsi_common_config RANKS 1
                  LABELS unit)
fsi_add_mpi_gtest(NAME config_timer SOURCES test_timer.cpp LIBS fsi_common_config RANKS 1 2
                  LABELS unit mpi)
fsi_add_mpi_gtest(NAME config_run_directory SOURCES test_run_directory.cpp LIBS fsi_common_config
                  RANKS 1 2 LABELS unit mpi)
