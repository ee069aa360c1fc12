# Fluid tests: unit (kernels, tableaux, time functions, config errors, convergence orders),
# mpi (rank-count agreement), regression (shrunk scenes through the fluid program).
add_library(fsi_fluid_test_support STATIC fluid_test_meshes.cpp)
target_link_libraries(fsi_fluid_test_support PUBLIC fsi_fluid_solver)
target_include_directories(fsi_fluid_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

fsi_add_gtest(NAME fluid_tableau SOURCES test_butcher_tableau.cpp LIBS fsi_fluid_solver LABELS unit)
target_sources(fsi_fluid_test_support PRIVATE taylor_green.cpp)
fsi_add_mpi_gtest(NAME fluid_convergence SOURCES test_convergence.cpp LIBS fsi_fluid_test_support
                  RANKS 1 LABELS unit)
fsi_add_gtest(NAME fluid_p1_operators SOURCES test_p1_operators.cpp LIBS fsi_fluid_test_support
              LABELS unit)
fsi_add_mpi_gtest(NAME fluid_rank_agreement SOURCES test_rank_agreement.cpp
                  LIBS fsi_fluid_test_support RANKS 1 2 4 LABELS mpi)
