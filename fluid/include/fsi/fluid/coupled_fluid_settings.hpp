#pragma once
// The `coupling:` block of a fluid.yaml: present means the scene is coupled (Oks et al. 2022,
// Algorithm 1) and the fluid program runs its coupled driver (coupled_fluid_driver.hpp) instead of
// running alone.
//
//   coupling:
//     transport: {kind: mpmd}            # coupler/coupling_config.hpp, the same as the solid's
//     location: {outside: error}         # how solid nodes are located in the fluid cells
//     flow_speed: 6.0                    # m/s, the largest speed the flow is expected to reach
//     check_time_step: true              # refuse a fixed time.dt above a program's stable step
//     stability_check_every: 100         # steps between checks of the convective limit
//     forces: {name: body, boundaries: [cylinder]}  # rigid part of the body: drag/lift
//     reference: {tip_x_mean: -2.69e-3, ...}        # printed beside the results, errors in summary
//     periodic_tolerance: 0.02, force_harmonics: 10 # the statistics (statistics_settings.hpp)
//
// What the two programs must agree on (time step, end time, fluid density, transport) is not read
// twice: each program puts its value into the handshake's SharedSettings, so a mismatch stops both
// with a list of the differing keys.
#include <optional>
#include <string>
#include <vector>

#include "fsi/common/config_block.hpp"
#include "fsi/common/config_reference.hpp"
#include "fsi/coupler/settings.hpp"
#include "fsi/postprocess/statistics_settings.hpp"

namespace fsi::fluid {

/// @brief Settings of the fluid program in a coupled run (the fluid.yaml `coupling:` block).
struct CoupledFluidSettings {
  coupler::TransportSettings transport;
  coupler::LocationSettings location;
  /// Speed (m/s) for the convective limit at start; 0: twice the largest boundary speed.
  double flow_speed = 0.0;
  /// Refuse (before the first step) a fixed time step above the stable step of either program.
  bool check_time_step = true;
  /// Steps between checks of the current convective limit against the agreed time step (0: off).
  int stability_check_every = 100;
  /// Boundary tags of the rigid part of the immersed body (e.g. the cylinder); empty: none.
  /// Its reaction is added to the flag's hydrodynamic force (coupled_body_force.hpp).
  std::vector<std::string> body_boundaries;
  /// How the run's periodic statistics are taken: periodic_tolerance, force_harmonics and
  /// reference (read by postprocess, statistics_settings.hpp).
  postprocess::StatisticsSettings statistics;
};

/// @brief Read the `coupling` block of the fluid config's root; std::nullopt when absent.
/// Every key is documented where it is read (coupled_fluid_settings.cpp); errors name
/// file:line:column and the key path.
std::optional<CoupledFluidSettings> read_coupled_fluid_settings(common::config::Block root);

/// @brief The fluid program's config schema for --print-config-reference and docs/config.md:
/// fluid.yaml's keys and the coupled driver's `coupling` block (here, not beside the solver's
/// reader, since the solver library cannot see the coupled one).
common::config::Schema coupled_fluid_config_schema();

}  // namespace fsi::fluid
