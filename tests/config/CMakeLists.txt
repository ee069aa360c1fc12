# Config layer, command line, run directory, timers, progress (label unit; MPI parts label mpi).
fsi_add_gtest(NAME config_rules SOURCES test_config_rules.cpp LIBS fsi_common_config LABELS unit)
