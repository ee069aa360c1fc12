# Tests of the solid solver (solid/): unit tests on tiny structured meshes (tests/solid/box_mesh.*)
# and regression runs of the `solid` program on coarse Turek-Hron CSM scenes.
add_library(fsi_solid_test_support STATIC box_mesh.cpp)
target_link_libraries(fsi_solid_test_support PUBLIC fsi::solid)

fsi_add_gtest(NAME solid_material SOURCES test_material.cpp LIBS fsi::solid LABELS unit)
fsi_add_gtest(NAME solid_tangent SOURCES test_tangent.cpp LIBS fsi_solid_test_support LABELS unit)
fsi_add_gtest(NAME solid_homogeneous SOURCES test_homogeneous.cpp LIBS fsi_solid_test_support
              LABELS unit)
fsi_add_gtest(NAME solid_convergence_3d SOURCES test_convergence_3d.cpp LIBS fsi_solid_test_support
              LABELS unit)
fsi_add_gtest(NAME solid_dynamics SOURCES test_dynamics.cpp LIBS fsi_solid_test_support LABELS unit)
fsi_add_gtest(NAME solid_newton SOURCES test_newton.cpp LIBS fsi_solid_test_support LABELS unit)
fsi_add_gtest(NAME solid_fsi_mode SOURCES test_fsi_mode.cpp LIBS fsi_solid_test_support LABELS unit)
fsi_add_gtest(NAME solid_coupling_points SOURCES test_coupling_points.cpp LIBS fsi_solid_test_support
              LABELS unit)
fsi_add_gtest(NAME solid_periodic_statistics
              SOURCES test_periodic_statistics.cpp test_periodic_statistics_unchanged.cpp LIBS fsi::solid
              LABELS unit)
fsi_add_gtest(NAME solid_bad_input SOURCES test_bad_input.cpp LIBS fsi_solid_test_support LABELS unit)
fsi_add_gtest(NAME solid_extremes SOURCES test_extremes.cpp LIBS fsi_solid_test_support LABELS unit)
fsi_add_gtest(NAME solid_linear_solver SOURCES test_linear_solver.cpp LIBS fsi::solid LABELS unit)
fsi_add_gtest(NAME solid_program SOURCES test_program.cpp LIBS yaml-cpp LABELS regression
              TIMEOUT 600)
fsi_set_mpi_env(solid_program)
add_dependencies(solid_program solid)
