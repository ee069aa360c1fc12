#pragma once
// The `coupling:` block of a solid.yaml: present means the scene is coupled (Oks et al. 2022,
// Algorithm 1) and the solid program runs its coupled driver (coupled_solid_driver.hpp) in FSI mode
// instead of its own dynamics.
//
//   coupling:
//     transport: {kind: mpmd}     # coupler/coupling_config.hpp, the same as the fluid's
//     fluid_density: 1000         # kg/m^3: rho_f, for the extra inertia (rho_s - rho_f) and the
//                                 # flag force; the handshake checks it equals the fluid's density
//     safety: 0.5                 # dt = safety * critical step (coupled_critical_step.hpp)
//     check_time_step: true       # refuse a fixed time.dt above the critical step
//     extra_inertia: true         # carry (rho_s - rho_f) on the solid side (coupled_extra_inertia)
//     max_speed: 0                # m/s, stop when a node moves faster (0: no bound)
//
// The rest comes from the solid's own config (solid_config.hpp): the time step and the end time
// from `time:` (dt optional: absent means the agreed automatic step, coupled_time_step.hpp), the
// recorded material points from `points:` (the first one is the run's tip: tip_x, tip_y), the
// output intervals from `output:`.
#include <optional>
#include <string>
#include <vector>

#include "fsi/common/config_block.hpp"
#include "fsi/coupler/settings.hpp"
#include "fsi/solid/coupling_point_kind.hpp"

namespace fsi::solid {

/// @brief Settings of the solid program in a coupled run (the solid.yaml `coupling:` block).
struct CoupledSolidSettings {
  coupler::TransportSettings transport;
  double fluid_density = 0.0;  ///< rho_f (kg/m^3), required
  double safety = 0.5;         ///< on the critical step
  bool check_time_step = true;
  bool extra_inertia = true;
  double max_speed = 0.0;  ///< 0: no bound (non-finite velocities still stop the run)
  CouplingPointKind points = CouplingPointKind::nodes;  ///< where it meets the fluid
  int quadrature_degree = 4;  ///< of the cell rule whose points couple (points: quadrature)
};

/// @brief Read the `coupling` block of the solid config's root; std::nullopt when absent.
/// Every key is documented where it is read (coupled_solid_settings.cpp).
std::optional<CoupledSolidSettings> read_coupled_solid_settings(common::config::Block root);

}  // namespace fsi::solid
