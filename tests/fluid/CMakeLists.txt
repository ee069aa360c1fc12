# Fluid tests: unit (kernels, tableaux, time functions, config errors, convergence orders),
# mpi (rank-count agreement), regression (shrunk scenes through the fluid program).
add_library(fsi_fluid_test_support STATIC fluid_test_meshes.cpp)
target_link_libraries(fsi_fluid_test_support PUBLIC fsi_fluid_solver)
target_include_directories(fsi_fluid_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

fsi_add_gtest(NAME fluid_tableau SOURCES test_butcher_tableau.cpp LIBS fsi_fluid_solver LABELS unit)
fsi_add_gtest(NAME fluid_periodic_analysis SOURCES test_periodic_analysis.cpp LIBS fsi_fluid_solver
              LABELS unit)
target_sources(fsi_fluid_test_support PRIVATE taylor_green.cpp)
fsi_add_mpi_gtest(NAME fluid_convergence SOURCES test_convergence.cpp LIBS fsi_fluid_test_support
                  RANKS 1 LABELS unit)
fsi_add_mpi_gtest(NAME fluid_parabolic_slip_rim SOURCES test_parabolic_slip_rim.cpp
                  LIBS fsi_fluid_test_support RANKS 1 2 LABELS mpi)
fsi_add_mpi_gtest(NAME fluid_convergence_3d SOURCES test_convergence_3d.cpp
                  LIBS fsi_fluid_test_support RANKS 1 LABELS unit)
fsi_add_gtest(NAME fluid_p1_operators SOURCES test_p1_operators.cpp LIBS fsi_fluid_test_support
              LABELS unit)
fsi_add_mpi_gtest(NAME fluid_rank_agreement SOURCES test_rank_agreement.cpp
                  LIBS fsi_fluid_test_support RANKS 1 2 4 LABELS mpi)
fsi_add_mpi_gtest(NAME fluid_bad_input SOURCES test_bad_input.cpp LIBS fsi_fluid_test_support
                  RANKS 1 LABELS unit)
fsi_add_mpi_gtest(NAME fluid_stability SOURCES test_stability.cpp LIBS fsi_fluid_test_support
                  RANKS 1 LABELS unit)

# Program-level tests: the fluid executable on real scenes (tests/fluid/program_tests.sh).
foreach(np 1 2)
  add_test(NAME fluid_program_unstable.np${np}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/program_tests.sh unstable $<TARGET_FILE:fluid> ${np})
  fsi_set_mpi_env(fluid_program_unstable.np${np})
  set_tests_properties(fluid_program_unstable.np${np} PROPERTIES LABELS "unit" PROCESSORS ${np}
                       TIMEOUT 120)
  add_test(NAME fluid_regression_dfg_2d_1.np${np}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/program_tests.sh regression $<TARGET_FILE:fluid> ${np})
  fsi_set_mpi_env(fluid_regression_dfg_2d_1.np${np})
  set_tests_properties(fluid_regression_dfg_2d_1.np${np} PROPERTIES LABELS "regression"
                       PROCESSORS ${np} TIMEOUT 300)
  add_test(NAME fluid_regression_dfg_3d_1z.np${np}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/program_tests.sh dfg3d $<TARGET_FILE:fluid> ${np})
  fsi_set_mpi_env(fluid_regression_dfg_3d_1z.np${np})
  set_tests_properties(fluid_regression_dfg_3d_1z.np${np} PROPERTIES LABELS "regression"
                       PROCESSORS ${np} TIMEOUT 300)
endforeach()
fsi_add_mpi_gtest(NAME fluid_pressure_solvers SOURCES test_pressure_solvers.cpp
                  LIBS fsi_fluid_test_support RANKS 1 2 LABELS mpi)
fsi_add_mpi_gtest(NAME fluid_boundary_conditions SOURCES test_boundary_conditions.cpp
                  LIBS fsi_fluid_test_support RANKS 1 2 LABELS mpi)
