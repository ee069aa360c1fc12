// Choice of the pressure solver from the config.
#include "fsi/fluid/pressure_solver.hpp"

#include "fsi/fluid/fluid_config.hpp"

namespace fsi::fluid {

std::unique_ptr<PressureSolver> make_pressure_solver(const PressureSolverSettings& settings,
                                                     const DistributedCsr& matrix) {
  if (settings.type == PressureSolverType::direct)
    return make_direct_pressure_solver(matrix, settings.supernodal);
  return make_amg_cg_pressure_solver(matrix, settings.tolerance, settings.max_iterations,
                                     settings.log_every_solve);
}

}  // namespace fsi::fluid
