// coupling-bench: time of one coupling exchange (locate, spread, interpolate, communicate) and
// the load balance of solid nodes over fluid ranks. One job, split into Nf fluid ranks and one
// solid rank (transport split, or mpi-port / socket inside the same job):
//
//   mpirun -np $((Nf + 1)) coupling-bench --fluid-ranks Nf --cells-per-side 26 --solid-nodes 5000
//
// Fluid mesh: [0,1]^3, 6 n^3 tetrahedra (n = --cells-per-side; --dim 2: [0,1]^2, 2 n^2
// triangles). Solid: nodes on a sphere (circle) of radius 0.25 rotating slowly about the centre,
// so the cached walk is exercised every step.
// Prints one table row: medians over --steps steps (after --warmup), of the solid's round trip
// (send to velocities back: the whole exchange as the solid sees it) and of the fluid ranks'
// phases (the slowest rank each step), and the imbalance max/mean of owned solid nodes.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "fake_solid_nodes.hpp"
#include "fsi/common/box_mesh.hpp"
#include "fsi/common/distributed_mesh.hpp"
#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "fsi/coupler/coupler.hpp"
#include "program_support.hpp"

namespace fc = fsi::coupler;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

double max_over(MPI_Comm comm, double value) {
  MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_DOUBLE, MPI_MAX, comm);
  return value;
}

}  // namespace

int main(int argc, char** argv) {
  return fc::tools::run_program("coupling-bench", argc, argv, [&](auto& participant) {
    std::set<std::string> keys = fc::tools::transport_keys();
    keys.insert({"fluid-ranks", "cells-per-side", "solid-nodes", "steps", "warmup", "dim"});
    const fc::tools::Arguments args(argc, argv, keys);
    const int n = args.integer("cells-per-side", 26);
    const std::int64_t solid_nodes = args.integer("solid-nodes", 5000);
    const int steps = args.integer("steps", 20);
    const int warmup = args.integer("warmup", 2);
    const int world_size = fsi::common::comm_size(MPI_COMM_WORLD);
    const int world_rank = fsi::common::comm_rank(MPI_COMM_WORLD);
    const int nf = args.integer("fluid-ranks", world_size - 1);
    FSI_CHECK(nf + 1 == world_size, "coupling-bench: run on --fluid-ranks + 1 ranks (got "
                                        << world_size << " for " << nf << " fluid ranks)");
    const fc::Side side = world_rank < nf ? fc::Side::fluid : fc::Side::solid;
    fc::TransportSettings transport = fc::tools::transport_from(args);
    if (!args.has("transport"))
      transport.kind = fc::TransportKind::split;
    MPI_Comm side_comm = MPI_COMM_NULL;
    MPI_Comm_split(MPI_COMM_WORLD, side == fc::Side::fluid ? 0 : 1, world_rank, &side_comm);
    const MPI_Comm base = transport.kind == fc::TransportKind::split ? MPI_COMM_WORLD : side_comm;
    participant = std::make_unique<fc::Participant>(base, side, transport);
    const MPI_Comm comm = participant->comm();
    const int dim = args.integer("dim", 3);
    const double omega = 0.2;  // rad per step about z: nodes move ~0.05 cell per step
    std::vector<double> row(8, 0.0);

    if (side == fc::Side::fluid) {
      const auto t0 = std::chrono::steady_clock::now();
      const auto global = fsi::common::box_mesh({.dim = dim, .cells = {n, n, n}});
      const auto mesh = fsi::common::distribute(global, comm);
      fc::FluidCoupling coupling(*participant, mesh, fc::FluidCouplingSettings{});
      const double setup =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const std::size_t local = static_cast<std::size_t>(mesh.num_local_nodes());
      std::vector<double> u(local * dim), force(local * dim);
      for (std::size_t i = 0; i < local; ++i) {
        fc::tools::fake_fluid_velocity(dim, mesh.local.node(static_cast<std::int32_t>(i)), 0,
                                       &u[i * dim]);
      }
      std::vector<double> locate, spread, interpolate, receive_send;
      double imbalance = 0;
      int step = 0;
      fc::FluidCouplingTimings last{};
      while (coupling.receive()) {
        coupling.spread(force);
        coupling.send_velocities(u);
        const fc::FluidCouplingTimings& t = coupling.timings();
        if (step >= warmup) {
          locate.push_back(max_over(comm, t.locate - last.locate));
          spread.push_back(max_over(comm, t.spread - last.spread));
          interpolate.push_back(max_over(comm, t.interpolate - last.interpolate));
          receive_send.push_back(max_over(comm, t.receive - last.receive + t.send - last.send));
        }
        last = t;
        ++step;
      }
      double owned = static_cast<double>(coupling.owned_solid_nodes().size());
      const double most = max_over(comm, owned);
      MPI_Allreduce(MPI_IN_PLACE, &owned, 1, MPI_DOUBLE, MPI_SUM, comm);
      imbalance = most / (owned / nf);
      coupling.finalize();
      if (fsi::common::comm_rank(comm) == 0) {
        row = {static_cast<double>(mesh.num_global_cells),
               median(locate),
               median(spread),
               median(interpolate),
               median(receive_send),
               imbalance,
               setup,
               0};
      }
    } else {
      std::vector<double> x = fc::tools::fake_solid_positions(dim, solid_nodes);
      std::vector<std::int64_t> ids(static_cast<std::size_t>(solid_nodes));
      for (std::int64_t i = 0; i < solid_nodes; ++i) ids[i] = i;
      fc::SolidCoupling coupling(*participant, dim, ids, fc::SolidCouplingSettings{});
      std::vector<double> f(x.size(), 0.0), u(x.size());
      std::vector<double> round_trip;
      const std::vector<double> x0 = x;
      for (int step = 0; step < warmup + steps; ++step) {
        const double a = omega * step / n;  // rotate about the vertical axis through the centre
        for (std::int64_t i = 0; i < solid_nodes; ++i) {
          const double dx = x0[dim * i] - 0.5, dy = x0[dim * i + 1] - 0.5;
          x[dim * i] = 0.5 + std::cos(a) * dx - std::sin(a) * dy;
          x[dim * i + 1] = 0.5 + std::sin(a) * dx + std::cos(a) * dy;
          fc::tools::fake_solid_force(dim, i, &x[dim * i], &f[dim * i]);
        }
        const auto t0 = std::chrono::steady_clock::now();
        coupling.send(x, f);
        coupling.receive_velocities(u);
        if (step >= warmup) {
          round_trip.push_back(
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        }
      }
      coupling.finalize();
      row[7] = median(round_trip);
    }
    // Gather the row on world rank 0 (fluid rank 0 has the fluid part, the solid rank the rest).
    MPI_Allreduce(MPI_IN_PLACE, row.data(), static_cast<int>(row.size()), MPI_DOUBLE, MPI_SUM,
                  MPI_COMM_WORLD);
    if (world_rank == 0) {
      std::printf(
          "| %9.0f | %7lld | %d | %9.3f | %8.3f | %8.3f | %8.3f | %8.3f | %5.2f | %6.1f |\n",
          row[0], static_cast<long long>(solid_nodes), nf, 1e3 * row[7], 1e3 * row[1], 1e3 * row[2],
          1e3 * row[3], 1e3 * row[4], row[5], row[6]);
    }
    MPI_Comm_free(&side_comm);
  });
}
