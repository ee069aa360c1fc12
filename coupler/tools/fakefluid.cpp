// fakefluid: the fluid side of the coupling without physics, for program-level tests.
//
//   mpirun -np 2 fakefluid --transport mpmd --dim 2 --cells 16 --out fluid.txt : -np 1 fakesolid
//   ...
//
// Fluid mesh: [0,1]^dim with --cells cells per direction. Velocity: the linear field of
// fake_fluid_velocity() (P1 interpolation reproduces it exactly). Each step it spreads the solid
// forces and writes (rank 0, to --out) the total spread force and <u, J^T f> with 17 digits, so
// that runs over different transports can be compared byte for byte. --pause-before-step k
// sleeps 2 s before receiving step k (so that a partner's message of that step is already in
// flight when the fluid matches it).
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

#include "fsi/common/box_mesh.hpp"
#include "fsi/common/distributed_mesh.hpp"
#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "fsi/coupler/fluid_coupling.hpp"
#include "program_support.hpp"

namespace fc = fsi::coupler;

int main(int argc, char** argv) {
  return fc::tools::run_program("fakefluid", argc, argv, [&](auto& participant) {
    std::set<std::string> keys = fc::tools::transport_keys();
    keys.insert({"dim", "cells", "out", "expect-solid-nodes", "dt", "pause-before-step"});
    const fc::tools::Arguments args(argc, argv, keys);
    const int dim = args.integer("dim", 2);
    const int cells = args.integer("cells", 16);
    participant = std::make_unique<fc::Participant>(MPI_COMM_WORLD, fc::Side::fluid,
                                                    fc::tools::transport_from(args));
    const MPI_Comm comm = participant->comm();
    int rank = 0;
    MPI_Comm_rank(comm, &rank);
    const auto global = fsi::common::box_mesh({.dim = dim, .cells = {cells, cells, cells}});
    const auto mesh = fsi::common::distribute(global, comm);

    fc::FluidCouplingSettings settings;
    settings.program_name = "fakefluid";
    settings.shared.set("dt", args.number("dt", 0.01));
    settings.expected_solid_nodes = args.integer("expect-solid-nodes", -1);
    fc::FluidCoupling coupling(*participant, mesh, settings);

    FILE* out = nullptr;
    if (rank == 0 && args.has("out")) {
      out = std::fopen(args.text("out", "").c_str(), "w");
      FSI_CHECK(out, args.text("out", "") << ": cannot write");
    }
    const std::size_t n = static_cast<std::size_t>(mesh.num_local_nodes());
    std::vector<double> u(n * dim), force(n * dim);
    int step = 0;
    const int pause_before = args.integer("pause-before-step", -1);
    for (;;) {
      if (step == pause_before)
        std::this_thread::sleep_for(std::chrono::seconds(2));
      if (!coupling.receive())
        break;
      coupling.spread(force);
      double sums[4] = {0, 0, 0, 0};  // total force (dim), then <u, F>
      for (std::size_t i = 0; i < n; ++i) {
        fc::tools::fake_fluid_velocity(dim, mesh.local.node(static_cast<std::int32_t>(i)), step,
                                       &u[i * dim]);
      }
      for (std::int32_t i = 0; i < mesh.num_owned_nodes; ++i) {
        for (int k = 0; k < dim; ++k) {
          sums[k] += force[i * dim + k];
          sums[3] += u[i * dim + k] * force[i * dim + k];
        }
      }
      MPI_Allreduce(MPI_IN_PLACE, sums, 4, MPI_DOUBLE, MPI_SUM, comm);
      if (out) {
        std::fprintf(out, "step %d total_force", step);
        for (int k = 0; k < dim; ++k) std::fprintf(out, " %.17g", sums[k]);
        std::fprintf(out, " u_dot_spread %.17g\n", sums[3]);
      }
      coupling.send_velocities(u);
      ++step;
    }
    coupling.finalize();
    if (out)
      std::fclose(out);
    if (rank == 0) {
      std::printf("fakefluid: %d steps with %lld solid nodes on %d fluid ranks\n", step,
                  static_cast<long long>(coupling.num_solid_nodes()), fsi::common::comm_size(comm));
    }
  });
}
