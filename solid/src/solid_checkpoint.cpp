// The solid's part of a checkpoint (see solid_checkpoint.hpp).
#include "fsi/solid/solid_checkpoint.hpp"

#include <vector>

#include "fsi/common/log.hpp"
#include "fsi/common/run_guard.hpp"

namespace fsi::solid {

void read_solid_restart(MPI_Comm comm, const std::filesystem::path& restart_path,
                        const std::string& config_hash,
                        const std::function<void(const common::CheckpointReader&)>& read) {
  const common::CheckpointReader r(comm, common::resolve_restart(comm, restart_path, "solid"),
                                   "solid");
  // Not enforced: running on with a later time.end_time is the common reason to restart.
  if (r.identity().config_hash != config_hash)
    common::log::warning("restart: the config differs from the one ", r.path().string(),
                         " was written with (", r.identity().config_hash, ")");
  read(r);
  common::log::info("restarted from ", r.path().string(), ": step ", r.step(), ", t = ", r.time(),
                    " s");
}

void write_nodal(common::CheckpointWriter& writer, MPI_Comm comm, const char* name,
                 std::span<const double> values, std::int64_t num_nodes, int dim) {
  writer.write(name, common::CheckpointLayout::replicated(comm, num_nodes), values, dim);
}

void read_nodal(const common::CheckpointReader& reader, MPI_Comm comm, const char* name,
                std::span<double> values, std::int64_t num_nodes, int dim) {
  reader.read(name, common::CheckpointLayout::replicated(comm, num_nodes), values, dim);
}

void write_newmark_state(common::CheckpointWriter& writer, MPI_Comm comm,
                         const NewmarkIntegrator& integrator, std::int64_t num_nodes, int dim) {
  write_nodal(writer, comm, "displacement", integrator.displacement(), num_nodes, dim);
  write_nodal(writer, comm, "velocity", integrator.velocity(), num_nodes, dim);
  write_nodal(writer, comm, "acceleration", integrator.acceleration(), num_nodes, dim);
}

void restore_newmark_state(const common::CheckpointReader& reader, MPI_Comm comm,
                           NewmarkIntegrator& integrator, std::int64_t num_nodes, int dim) {
  const auto n = static_cast<std::size_t>(num_nodes * dim);
  std::vector<double> d(n), v(n), a(n);
  read_nodal(reader, comm, "displacement", d, num_nodes, dim);
  read_nodal(reader, comm, "velocity", v, num_nodes, dim);
  read_nodal(reader, comm, "acceleration", a, num_nodes, dim);
  integrator.restore(d, v, a, reader.time(), static_cast<long>(reader.step()));
}

}  // namespace fsi::solid
