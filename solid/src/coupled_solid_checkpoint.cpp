// The coupled solid's checkpoint, read back on restart (coupled_solid_loop.hpp; written by
// CoupledSolidLoop::write_checkpoint).
#include "coupled_solid_loop.hpp"
#include "fsi/common/error.hpp"
#include "fsi/solid/solid_checkpoint.hpp"

namespace fsi::solid {

CoupledSolidRestart read_coupled_solid_restart(MPI_Comm comm, const std::filesystem::path& path,
                                               const std::string& config_hash,
                                               const SolidModel& model) {
  CoupledSolidRestart out;
  const std::int64_t nodes = model.num_nodes();
  const int dim = model.dim();
  read_solid_restart(comm, path, config_hash, [&](const common::CheckpointReader& r) {
    FSI_CHECK(r.has_array("extra_inertia_force"),
              r.path().string() << ": no extra_inertia_force in this checkpoint (written by a "
                                   "standalone solid run?); a coupled run restarts from a coupled "
                                   "run's checkpoint");
    out.step = r.step();
    for (auto* v : {&out.displacement, &out.velocity, &out.extra_force})
      v->resize(static_cast<std::size_t>(model.num_dofs()));
    read_nodal(r, comm, "displacement", out.displacement, nodes, dim);
    read_nodal(r, comm, "velocity", out.velocity, nodes, dim);
    read_nodal(r, comm, "extra_inertia_force", out.extra_force, nodes, dim);
  });
  return out;
}

}  // namespace fsi::solid
