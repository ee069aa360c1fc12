# Tests of the immersed FSI (issue 6): units of the coupled drivers, and whole coupled runs of the
# two programs through build/bin/fsirun on the tiny scene configs/fsi-tiny.

# fsirun and fsi-plot-tip land in build/bin (scripts/CMakeLists.txt; it guards against a second
# inclusion, e.g. once the top level adds it too).
get_property(_fsi_scripts_done GLOBAL PROPERTY FSI_SCRIPTS_CONFIGURED)
if(NOT _fsi_scripts_done)
  add_subdirectory(${PROJECT_SOURCE_DIR}/scripts ${PROJECT_BINARY_DIR}/scripts)
endif()

fsi_add_gtest(NAME fsi_fluid_side SOURCES statistics_test.cpp qoi_table_test.cpp
              LIBS fsi::fluid LABELS unit)
fsi_add_gtest(NAME fsi_solid_side SOURCES extra_inertia_test.cpp critical_step_test.cpp
              LIBS fsi::solid LABELS unit)
fsi_add_mpi_gtest(NAME fsi_time_step_agreement SOURCES time_step_agreement_test.cpp
                  LIBS fsi::fluid fsi::solid RANKS 2 LABELS mpi coupling)

# The `fluid` program dispatches to its coupled driver (fluid/app/main.cpp) but fluid/CMakeLists.txt
# links it with the solver library only; link the coupled part here until that file does.
if(TARGET fluid AND TARGET fsi_fluid_coupled)
  target_link_libraries(fluid PRIVATE fsi_fluid_coupled)
endif()
