// The fluid's part of a checkpoint (see fluid_checkpoint.hpp).
#include "fsi/fluid/fluid_checkpoint.hpp"

#include <set>
#include <system_error>
#include <vector>

#include "fsi/common/error.hpp"
#include "fsi/common/log.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "fsi/common/run_guard.hpp"

namespace fsi::fluid {
namespace {

/// Step of "<prefix>_<step>.h5" (list_checkpoints gives only such names).
std::int64_t step_of(const std::filesystem::path& file, std::string_view prefix) {
  return std::stoll(file.stem().string().substr(prefix.size() + 1));
}

/// The newest fluid checkpoint in `dir` (or dir/checkpoints) whose step the partner also wrote
/// there; empty when there is none (then the fluid's own newest is used). Rank 0 decides.
std::filesystem::path paired_checkpoint(MPI_Comm comm, const std::filesystem::path& dir,
                                        std::string_view partner) {
  std::string chosen;
  std::error_code ec;
  if (common::comm_rank(comm) == 0 && std::filesystem::is_directory(dir, ec)) {
    for (const auto& d : {dir, dir / "checkpoints"}) {
      const auto mine = common::list_checkpoints(d, "fluid");
      const auto theirs = common::list_checkpoints(d, partner);
      std::set<std::int64_t> partner_steps;
      for (const auto& f : theirs) partner_steps.insert(step_of(f, partner));
      for (auto f = mine.rbegin(); f != mine.rend() && chosen.empty(); ++f) {
        if (partner_steps.count(step_of(*f, "fluid")))
          chosen = f->string();
      }
      if (!mine.empty())
        break;  // the directory resolve_restart takes, too
    }
  }
  int size = static_cast<int>(chosen.size());
  MPI_Bcast(&size, 1, MPI_INT, 0, comm);
  chosen.resize(static_cast<std::size_t>(size));
  MPI_Bcast(chosen.data(), size, MPI_CHAR, 0, comm);
  return chosen;
}

}  // namespace

void write_fluid_state(common::CheckpointWriter& writer, const FluidSolver& solver,
                       std::span<const double> coupling_force) {
  const auto nodes = common::CheckpointLayout::nodes(solver.mesh());
  writer.write("velocity", nodes, solver.velocity(), solver.dim());
  writer.write("kinematic_pressure", nodes, solver.kinematic_pressure(), 1);
  if (!coupling_force.empty())
    writer.write("coupling_force", nodes, coupling_force, solver.dim());
  writer.set_scalar("last_dt", solver.last_dt());
}

FluidRestart restore_fluid_state(const std::filesystem::path& restart_path,
                                 const std::string& config_hash, FluidSolver& solver,
                                 std::span<double> coupling_force, std::string_view partner) {
  const MPI_Comm comm = solver.mesh().comm;
  std::filesystem::path file =
      partner.empty() ? std::filesystem::path() : paired_checkpoint(comm, restart_path, partner);
  if (file.empty())
    file = common::resolve_restart(comm, restart_path, "fluid");
  const common::CheckpointReader r(comm, file, "fluid");
  // Not enforced: running on with a later time.end_time is the common reason to restart.
  if (r.identity().config_hash != config_hash)
    common::log::warning("restart: the config differs from the one ", r.path().string(),
                         " was written with (", r.identity().config_hash, ")");
  const auto nodes = common::CheckpointLayout::nodes(solver.mesh());
  const int dim = solver.dim();
  std::vector<double> u(nodes.local_global.size() * dim), phi(nodes.local_global.size());
  r.read("velocity", nodes, u, dim);
  r.read("kinematic_pressure", nodes, phi, 1);
  if (!coupling_force.empty()) {
    FSI_CHECK(r.has_array("coupling_force"),
              r.path().string() << ": no coupling_force in this checkpoint (written by a "
                                   "standalone fluid run?); a coupled run restarts from a "
                                   "coupled run's checkpoint");
    r.read("coupling_force", nodes, coupling_force, dim);
  }
  solver.restore(u, phi, r.time(), r.step(), r.scalar_double("last_dt"));
  common::log::info("restarted from ", r.path().string(), ": step ", r.step(), ", t = ", r.time(),
                    " s");
  return {r.path(), r.step(), r.time()};
}

}  // namespace fsi::fluid
