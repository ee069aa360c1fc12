#pragma once
// The fluid program's configuration as typed structs, and the reader that fills them from a
// config::Block (each key is documented where it is read, in fluid_config.cpp).
//
// fluid.yaml layout (see configs/dfg-2d-1/fluid.yaml for a complete example):
//   mesh:        {geometry: scene.geo, size: 0.02}  or  {file: scene.msh}
//   fluid:       {density, kinematic_viscosity}
//   initial_velocity: [0, 0]
//   boundary_conditions: [{tag, type, ...}, ...]   (boundary_conditions.hpp)
//   time:        {scheme | tableau, dt | adaptive, end_time, max_steps}
//   pressure_solver: {type: direct | amg_cg, tolerance, max_iterations}
//   output:      {every, vorticity, qoi_every}
//   quantities:  {forces: [...], probes: [...], pressure_difference, analysis}
//   stability:   {max_speed, max_kinetic_energy}
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fsi/common/config_block.hpp"
#include "fsi/common/mesh_parameters.hpp"
#include "fsi/common/run_guard.hpp"
#include "fsi/fluid/boundary_conditions.hpp"
#include "fsi/fluid/butcher_tableau.hpp"
#include "fsi/fluid/operator_forms.hpp"

namespace fsi::fluid {

/// @brief Where the mesh comes from: a .geo meshed at `size` through the common mesher, or a .msh.
struct MeshSettings {
  std::filesystem::path file;  ///< .geo or .msh, absolute (resolved against the config's folder)
  std::optional<double>
      size;  ///< .geo only: value of the .geo's "h" parameter (ONELAB Parameters/h)
  common::GeoParameters parameters;  ///< .geo only: its other parameters (mesh.parameters)
};

/// @brief Fluid properties. The solver works with the kinematic pressure p/rho (Oks et al. 2022,
/// eq. 1); pressures and forces are reported in physical units (times rho).
struct FluidProperties {
  double density = 1.0;              ///< rho, kg/m^3
  double kinematic_viscosity = 0.0;  ///< nu, m^2/s
};

struct TimeSettings {
  ButcherTableau tableau;      ///< from time.scheme or time.tableau
  std::optional<double> dt;    ///< fixed step (absent: adaptive)
  double safety = 0.8;         ///< adaptive: dt = safety * estimated stable step
  double dt_max = 0.0;         ///< adaptive: upper bound on dt (0: none)
  double end_time = 0.0;       ///< t_end, s
  std::int64_t max_steps = 0;  ///< stop after this many steps (0: no limit)
};

enum class PressureSolverType { direct, amg_cg };

struct PressureSolverSettings {
  PressureSolverType type = PressureSolverType::direct;
  bool supernodal = false;       ///< direct: CHOLMOD supernodal instead of simplicial factor
  double tolerance = 1e-10;      ///< amg_cg: relative residual ||r|| / ||b||
  int max_iterations = 500;      ///< amg_cg
  bool log_every_solve = false;  ///< amg_cg: log iterations and residual of every solve
};

struct OutputSettings {
  std::int64_t every = 0;      ///< XDMF every N steps (0: only the final state)
  std::int64_t qoi_every = 1;  ///< a qoi.csv row every N steps
  bool vorticity = false;      ///< add the (lumped L2-projected) vorticity to the XDMF output
};

/// @brief A force on a union of boundary tags, reported as drag/lift (and coefficients when a
/// reference is given): F = rho * (consistent reaction at the tags' Dirichlet nodes), see
/// forces.hpp.
struct ForceSettings {
  std::string name;  ///< column prefix: "<name>_drag", "<name>_lift"
  std::vector<std::string> boundaries;
  std::optional<double> reference_velocity;  ///< U for c = 2 F / (rho U^2 L) or 2 F / (rho U^2 A)
  std::optional<double> reference_length;    ///< L: D in 2D (a force per unit depth)
  std::optional<double> reference_area;      ///< A: D*H of a 3D body (exclusive with L)
  std::vector<double> drag_direction;        ///< default e_x
  std::vector<double> lift_direction;        ///< default e_y
};

/// @brief A pressure probe at a fixed point.
struct ProbeSettings {
  std::string name;
  std::vector<double> x;
};

enum class AnalysisKind { none, steady, periodic };

struct QuantitySettings {
  std::vector<ForceSettings> forces;
  std::vector<ProbeSettings> probes;
  /// names of two probes: pressure_difference = p(first) - p(second)
  std::optional<std::pair<std::string, std::string>> pressure_difference;
  AnalysisKind analysis = AnalysisKind::none;
  std::string analysis_signal;        ///< periodic: the qoi column whose maxima define the period
  int analysis_periods = 3;           ///< periodic: number of settled periods averaged
  double analysis_tolerance = 0.005;  ///< periodic: relative spread of period and peaks to settle
  /// Reference values of summary keys (benchmark data): the summary adds <key>_reference and
  /// <key>_error (relative) and the log prints value, reference and error.
  std::vector<std::pair<std::string, double>> references;
};

struct StabilitySettings {
  double max_speed = 0.0;  ///< stop when max |u| exceeds this (0: 100 x boundary speed)
  double max_kinetic_energy =
      0.0;  ///< stop when KE = 1/2 int |u|^2 exceeds this (0: from max_speed)
};

struct FluidConfig {
  std::string source;  ///< the config file
  MeshSettings mesh;
  FluidProperties fluid;
  ViscousForm viscous_form = ViscousForm::laplacian;
  ConvectionForm convection = ConvectionForm::emac;
  std::vector<double> initial_velocity;  ///< dim entries (empty: zero)
  std::vector<BoundaryConditionSpec> boundary_conditions;
  TimeSettings time;
  PressureSolverSettings pressure;
  OutputSettings output;
  QuantitySettings quantities;
  StabilitySettings stability;
  common::CheckpointSettings checkpoint;  ///< when to write checkpoints (docs/operations.md)
};

/// @brief Read the whole fluid config from the root block (the caller runs root.finish()).
/// Throws fsi::common::Error with file:line:col and key path for every malformed value: missing
/// keys, non-positive density or viscosity, unknown scheme, a bad tableau, two conditions on one
/// tag, a flow-rate table that is unsorted or holds non-numbers, unknown probe names.
/// Checks that need the mesh (a tag the mesh lacks) are made by FluidSolver's constructor.
/// Relative paths (mesh file, flow-rate tables) are resolved against config_file's folder.
FluidConfig read_fluid_config(common::config::Block root, const std::filesystem::path& config_file);

}  // namespace fsi::fluid
