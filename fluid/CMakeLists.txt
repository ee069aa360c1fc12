# fsi::fluid — the fluid library and the `fluid` executable (app/main.cpp) in build/bin/.
#
# Two static libraries, so that one under construction cannot break the other's build:
#   fsi_fluid_solver   the Navier–Stokes solver and the standalone program (src/*.cpp)
#   fsi_fluid_coupled  the fluid side of coupled runs (src/coupled/*.cpp), on top of the solver
# gathered into the umbrella target fsi::fluid (which the `fluid` executable links: its main()
# dispatches configs with a `coupling:` block to the coupled driver). The fluid tests link
# fsi_fluid_solver only. A coupled run's post-processing (qoi.csv, statistics, summary.yaml,
# fsi-statistics) is fsi::postprocess.
file(GLOB _solver_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB _coupled_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/coupled/*.cpp)

add_library(fsi_fluid_solver STATIC ${_solver_src})
target_include_directories(fsi_fluid_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The shedding analysis is fsi::postprocess's periodic statistics.
target_link_libraries(fsi_fluid_solver PUBLIC fsi::common fsi::postprocess)
# Pressure solvers: CHOLMOD (sparse direct, rank 0) and hypre (BoomerAMG + PCG, distributed).
target_link_libraries(fsi_fluid_solver PUBLIC fsi_dep::suitesparse fsi_dep::hypre)

add_library(fsi_fluid INTERFACE)
target_link_libraries(fsi_fluid INTERFACE fsi_fluid_solver)
if(_coupled_src)
  add_library(fsi_fluid_coupled STATIC ${_coupled_src})
  target_link_libraries(fsi_fluid_coupled PUBLIC fsi_fluid_solver fsi::coupler fsi::postprocess)
  target_link_libraries(fsi_fluid INTERFACE fsi_fluid_coupled)
else()
  target_link_libraries(fsi_fluid INTERFACE fsi::coupler)
endif()
add_library(fsi::fluid ALIAS fsi_fluid)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/main.cpp)
  add_executable(fluid app/main.cpp)
  # The coupled dispatch in main() (a `coupling:` block runs coupled_fluid_driver) needs fsi::fluid.
  target_link_libraries(fluid PRIVATE fsi::fluid)
  # Its keys go into docs/config.md (tests/config: update_config_reference, config_reference_uptodate).
  set_property(GLOBAL APPEND PROPERTY FSI_CONFIG_REFERENCE_PROGRAMS fluid)
endif()
