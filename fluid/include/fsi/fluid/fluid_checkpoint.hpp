#pragma once
// The fluid's part of a checkpoint (docs/operations.md): what is stored, and how a run resumes.
//
//   fluid_<step>.h5  /arrays/velocity             N x dim   u^n
//                    /arrays/kinematic_pressure   N x 1     Phi^n (p / rho)
//                    /arrays/coupling_force       N x dim   coupled runs: the last spread force
//                    /scalars/last_dt                       dt of the step that gave u^n
//
// Arrays are in the mesh's global node numbering, so a run restarts on any number of ranks.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "fsi/common/checkpoint.hpp"
#include "fsi/fluid/fluid_solver.hpp"

namespace fsi::fluid {

/// @brief Store the solver's state (and, when not empty, the coupling force: dim values per local
/// node) in a checkpoint being written. @note Collective.
void write_fluid_state(common::CheckpointWriter& writer, const FluidSolver& solver,
                       std::span<const double> coupling_force = {});

/// @brief Where a run resumed.
struct FluidRestart {
  std::filesystem::path file;
  std::int64_t step = 0;
  double time = 0.0;
};

/// @brief Resume `solver` from the checkpoint `--restart PATH` names (common::resolve_restart:
/// a file, a checkpoint directory or a run directory). Fills coupling_force (dim per local node)
/// when it is not empty; a checkpoint without one (a standalone run's) is refused then. Logs a
/// warning when the config differs from the one the checkpoint was written with. Throws Error on
/// every rank naming the file when it cannot be used.
///
/// `partner` (coupled runs: "solid"): when PATH is a directory that also holds the partner's
/// checkpoints, resume at the newest step both programs wrote. The solid writes its checkpoint
/// of a step only after the fluid has written its own, so a crash in between leaves the fluid one
/// checkpoint ahead; this picks the pair that exists (the handshake then checks that the solid
/// resumes at the same step). @note Collective.
FluidRestart restore_fluid_state(const std::filesystem::path& restart_path,
                                 const std::string& config_hash, FluidSolver& solver,
                                 std::span<double> coupling_force = {},
                                 std::string_view partner = {});

}  // namespace fsi::fluid
