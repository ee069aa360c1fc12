#pragma once
// The solid program's configuration (solid.yaml) as typed structs, and the reader that fills them
// from a config::Block; every key is documented where it is read (src/solid_config.cpp) and listed
// by `solid --print-config-reference`.
//
// solid.yaml layout (see configs/turek-hron-csm1/solid.yaml for a complete example):
//   mesh:      {file: flag.geo, size: 0.004}  (a .geo meshed with order 2 at run time) or {file:
//   x.msh} material:  {law: st_venant_kirchhoff | neo_hookean, density,
//               young + poisson | mu + lambda | shear_modulus + bulk_modulus}
//   body_force: [0, -2]                       (per unit mass: gravity)
//   boundary_conditions: [{type: fixed | displacement | traction | pressure, tag, ...}]
//   analysis:  static  -> load_stepping: {steps, max_cuts}
//              dynamic -> time: {dt, end_time}, newmark: {beta, gamma}, statistics: {periods}
//   newton:    {max_iterations, residual_tolerance, increment_tolerance, ...}
//   linear_solver: cholmod | umfpack | sparse_lu
//   points:    [{name: tip, x: [0.6, 0.2]}]   (qoi.csv <name>_x ...; summary keys)
//   output:    {every, qoi_every}
//   references: [{key: tip_displacement_x, value: -7.187e-3}]  (summary <key>_reference, _error)
// A top-level `coupling:` block (coupled_solid_settings.hpp) belongs to the coupled driver.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fsi/common/config_block.hpp"
#include "fsi/common/mesh_parameters.hpp"
#include "fsi/common/run_guard.hpp"
#include "fsi/solid/boundary_conditions.hpp"
#include "fsi/solid/linear_solver.hpp"
#include "fsi/solid/material.hpp"
#include "fsi/solid/newmark.hpp"
#include "fsi/solid/newton.hpp"
#include "fsi/solid/static_solver.hpp"

namespace fsi::solid {

/// @brief Where the mesh comes from: a .geo meshed with quadratic cells at `size`, or a .msh.
struct SolidMeshSettings {
  std::filesystem::path file;        ///< absolute (resolved against the config file's folder)
  std::optional<double> size;        ///< .geo only: its "h" parameter (ONELAB Parameters/h)
  common::GeoParameters parameters;  ///< .geo only: its other parameters (mesh.parameters)
};

enum class AnalysisKind { static_equilibrium, dynamic };

struct SolidTimeSettings {
  std::optional<double> dt;    ///< s; required for a standalone dynamic run
  double end_time = 0.0;       ///< s
  std::int64_t max_steps = 0;  ///< stop after this many steps (0: no limit)
};

struct SolidOutputSettings {
  std::int64_t every = 1;      ///< XDMF every N (load) steps; 0: the final state only
  std::int64_t qoi_every = 1;  ///< a qoi.csv row every N steps
};

/// @brief A material point whose displacement is recorded (<name>_x, <name>_y[, <name>_z]).
struct PointSettings {
  std::string name;
  std::vector<double> x;  ///< reference position
  std::string where;      ///< config location, for errors
};

/// @brief A reference value to compare a summary key with (validation scenes).
struct ReferenceValue {
  std::string key;
  double value = 0.0;
};

struct SolidConfig {
  std::string source;  ///< the config file
  SolidMeshSettings mesh;
  MaterialLaw law = MaterialLaw::st_venant_kirchhoff;
  LameParameters lame;
  double density = 0.0;
  BoundaryConditions conditions;
  AnalysisKind analysis = AnalysisKind::static_equilibrium;
  LoadSteppingSettings load_stepping;
  SolidTimeSettings time;
  NewmarkSettings newmark;
  int statistics_periods = 1;  ///< dynamic: full periods at the end used for mean/amplitude
  NewtonSettings newton;
  LinearSolverKind linear_solver = LinearSolverKind::cholmod;
  std::vector<PointSettings> points;
  SolidOutputSettings output;
  std::vector<ReferenceValue> references;
  fsi::common::CheckpointSettings checkpoint;  ///< dynamic and coupled runs (docs/operations.md)
};

/// @brief Read the solid config from the root block (the caller runs root.finish()).
/// Throws fsi::common::Error with file:line:col and key path for every malformed value (missing
/// keys, nu >= 0.5, E <= 0, two material pairs, beta <= 0, an unknown condition type, ...).
/// Checks that need the mesh (a tag it lacks, a P1 mesh, a point outside) are made when the model
/// is built. A `coupling` block, when present, is left for the coupled driver to read; it makes
/// time.dt optional.
SolidConfig read_solid_config(fsi::common::config::Block root,
                              const std::filesystem::path& config_file);

}  // namespace fsi::solid
