# fsi::fluid — the fluid library and the `fluid` executable (app/main.cpp) in build/bin/.
#
# Two static libraries, so that one under construction cannot break the other's build:
#   fsi_fluid_solver   the Navier–Stokes solver and the standalone program (src/*.cpp)
#   fsi_fluid_coupled  the fluid side of coupled runs (src/coupled_*.cpp), on top of the solver
# gathered into the umbrella target fsi::fluid (which the `fluid` executable links: its main()
# dispatches configs with a `coupling:` block to the coupled driver). The fluid tests link
# fsi_fluid_solver only.
file(GLOB _all_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
set(_solver_src ${_all_src})
list(FILTER _solver_src EXCLUDE REGEX "/coupled_[^/]*\\.cpp$")
set(_coupled_src ${_all_src})
list(FILTER _coupled_src INCLUDE REGEX "/coupled_[^/]*\\.cpp$")

add_library(fsi_fluid_solver STATIC ${_solver_src})
target_include_directories(fsi_fluid_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fsi_fluid_solver PUBLIC fsi::common)
# Pressure solvers: CHOLMOD (sparse direct, rank 0) and hypre (BoomerAMG + PCG, distributed).
target_link_libraries(fsi_fluid_solver PUBLIC fsi_dep::suitesparse fsi_dep::hypre)

add_library(fsi_fluid INTERFACE)
target_link_libraries(fsi_fluid INTERFACE fsi_fluid_solver)
if(_coupled_src)
  add_library(fsi_fluid_coupled STATIC ${_coupled_src})
  target_link_libraries(fsi_fluid_coupled PUBLIC fsi_fluid_solver fsi::coupler)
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
  # Re-analyse a finished coupled run's statistics with other settings (no re-run).
  add_executable(fsi-statistics app/fsi_statistics.cpp)
  target_link_libraries(fsi-statistics PRIVATE fsi::fluid)
endif()
