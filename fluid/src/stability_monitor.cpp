// Instability detection and its diagnosis (see stability_monitor.hpp).
#include "fsi/fluid/stability_monitor.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "fsi/common/reductions.hpp"

namespace fsi::fluid {

StabilityMonitor::StabilityMonitor(const FluidSolver& solver, const StabilitySettings& settings) {
  double speed = solver.boundary_state().max_boundary_speed();
  for (double v : solver.config().initial_velocity) speed = std::max(speed, std::abs(v));
  max_speed_ = settings.max_speed > 0
                   ? settings.max_speed
                   : (speed > 0 ? 100.0 * speed : std::numeric_limits<double>::infinity());
  const auto mass = solver.lumped_mass();
  double volume = 0;
  for (std::int32_t a = 0; a < solver.num_owned_nodes(); ++a) volume += mass[a];
  volume = common::global_sum(solver.mesh().comm, volume);
  max_kinetic_energy_ = settings.max_kinetic_energy > 0
                            ? settings.max_kinetic_energy
                            : 0.5 * volume * max_speed_ * max_speed_ / 100.0;
}

void StabilityMonitor::check(const FluidSolver& solver) const {
  const common::DistributedMesh& mesh = solver.mesh();
  const int d = solver.dim();
  const auto u = solver.velocity();
  const auto phi = solver.kinematic_pressure();
  // Worst owned node: the first non-finite one, else the fastest.
  struct {
    double score;
    int rank;
  } local{-1.0, common::comm_rank(mesh.comm)}, global{};
  std::int32_t first_bad = -1, fastest = -1;
  double top_speed = -1.0;
  for (std::int32_t a = 0; a < solver.num_owned_nodes(); ++a) {
    double u2 = 0;
    for (int k = 0; k < d; ++k) u2 += u[d * a + k] * u[d * a + k];
    if (!std::isfinite(u2) || !std::isfinite(phi[a])) {
      if (first_bad < 0)
        first_bad = a;
    } else if (std::sqrt(u2) > top_speed) {
      top_speed = std::sqrt(u2);
      fastest = a;
    }
  }
  // A non-finite node outranks any speed.
  const std::int32_t worst = first_bad >= 0 ? first_bad : fastest;
  local.score = first_bad >= 0 ? std::numeric_limits<double>::max() : top_speed;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE_INT, MPI_MAXLOC, mesh.comm);
  const bool non_finite = global.score == std::numeric_limits<double>::max();
  const double ke = non_finite ? 0.0 : solver.kinetic_energy();
  const bool too_fast = !non_finite && global.score > max_speed_;
  const bool too_energetic = !non_finite && ke > max_kinetic_energy_;
  if (!non_finite && !too_fast && !too_energetic)
    return;

  // Where: the worst node's global index and position, from the rank that holds it.
  std::vector<double> info(static_cast<std::size_t>(d + 1), 0.0);
  if (local.rank == global.rank && worst >= 0) {
    info[0] = static_cast<double>(mesh.global_node[worst]);
    for (int k = 0; k < d; ++k) info[k + 1] = mesh.local.node(worst)[k];
  }
  MPI_Bcast(info.data(), d + 1, MPI_DOUBLE, global.rank, mesh.comm);
  const StepLimit limit = non_finite ? StepLimit{} : solver.stable_step();
  std::ostringstream os;
  os << "the flow became unstable at step " << solver.steps() << ", t = " << solver.time()
     << " s (dt = " << solver.last_dt() << " s): ";
  if (non_finite) {
    os << "non-finite velocity or pressure";
  } else if (too_fast) {
    os << "|u| = " << global.score << " m/s exceeds stability.max_speed = " << max_speed_ << " m/s";
  } else {
    os << "kinetic energy " << ke
       << " exceeds stability.max_kinetic_energy = " << max_kinetic_energy_;
  }
  os << " at node " << static_cast<std::int64_t>(info[0]) << ", x = (";
  for (int k = 0; k < d; ++k) os << (k ? ", " : "") << info[k + 1];
  os << ")";
  if (!non_finite)
    os << "; the estimated stable step for this flow is " << limit.combined << " s";
  os << ". Reduce time.dt (or time.safety for an adaptive step); the output written so far is the "
        "last good state";
  FSI_FAIL(os.str());
}

}  // namespace fsi::fluid
