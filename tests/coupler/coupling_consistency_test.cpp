// Results that must not depend on how the coupling runs: the transport (bit for bit), the number
// of fluid ranks (interpolation bit for bit against a one-rank reference, spreading to round-off);
// and what happens when the partner is missing altogether.
#include <gtest/gtest.h>
#include <mpi.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "coupling_harness.hpp"
#include "fsi/common/box_mesh.hpp"
#include "fsi/common/error.hpp"
#include "transfer/point_locator.hpp"

namespace fsi::coupler::test {
namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

std::vector<double> ring_points(int count) {
  std::vector<double> x;
  for (int i = 0; i < count; ++i) {
    const double t = 2 * M_PI * i / count;
    x.push_back(0.5 + 0.3 * std::cos(t));
    x.push_back(0.5 + 0.3 * std::sin(t));
  }
  return x;
}

RunOptions moving_ring() {
  RunOptions o;
  o.steps = 3;
  o.dt = 0.02;
  return o;
}

TEST(CouplingConsistency, TheThreeTransportsGiveIdenticalResults) {
  const auto x = ring_points(240);
  const RunOptions o = moving_ring();
  const RunResult split = run_coupling(transport_settings(TransportKind::split), o, x);
  const RunResult port = run_coupling(transport_settings(TransportKind::mpi_port), o, x);
  const RunResult socket = run_coupling(transport_settings(TransportKind::socket), o, x);
  for (int step = 0; step < o.steps; ++step) {
    EXPECT_EQ(split.interpolated[step], port.interpolated[step]) << "step " << step;
    EXPECT_EQ(split.interpolated[step], socket.interpolated[step]) << "step " << step;
    EXPECT_EQ(split.fluid_force[step], port.fluid_force[step]) << "step " << step;
    EXPECT_EQ(split.fluid_force[step], socket.fluid_force[step]) << "step " << step;
  }
}

// The transfer computed on the whole mesh by brute force with the documented rule (the containing
// cell with the smallest global index), as one rank would.
struct Reference {
  std::vector<double> interpolated;
  std::vector<double> force;
  std::vector<double> force_magnitude;  ///< sum of |N_b f_A| per fluid node: the round-off scale
};

Reference reference_transfer(const common::Mesh& mesh, const std::vector<double>& x, int step,
                             const RunOptions& o) {
  const int dim = mesh.dim;
  Reference r;
  r.interpolated.assign(x.size(), 0.0);
  r.force.assign(mesh.x.size(), 0.0);
  r.force_magnitude.assign(mesh.x.size(), 0.0);
  const double tolerance = o.fluid.location.barycentric_tolerance;
  for (std::size_t a = 0; a < x.size() / dim; ++a) {
    std::int32_t best = -1;
    std::array<double, 4> weights{};
    for (std::int32_t c = 0; c < mesh.num_cells() && best < 0; ++c) {
      const double* v[4] = {};
      for (int i = 0; i <= dim; ++i) v[i] = mesh.node(mesh.cell(c)[i]);
      const auto l = detail::barycentric_in_simplex(dim, v, &x[a * dim]);
      bool inside = true;
      for (int i = 0; i <= dim; ++i) inside = inside && l[i] >= -tolerance;
      if (inside) {  // cells in increasing global index: the first one found is the owner
        best = c;
        weights = l;
      }
    }
    EXPECT_GE(best, 0) << "reference: solid node " << a << " in no cell";
    if (best < 0)
      continue;
    double f[3];
    for (int k = 0; k < dim; ++k) {
      f[k] = std::sin(1.3 * static_cast<double>(a) + 0.7 * k) + 0.25 * x[a * dim + k];
    }
    for (int k = 0; k < dim; ++k) r.interpolated[a * dim + k] = 0.0;
    for (int i = 0; i <= dim; ++i) {
      const std::int32_t b = mesh.cell(best)[i];
      double ub[3];
      linear_velocity(dim, mesh.node(b), step, ub);
      for (int k = 0; k < dim; ++k) {
        r.interpolated[a * dim + k] += weights[i] * ub[k];
        r.force[b * dim + k] += weights[i] * f[k];
        r.force_magnitude[b * dim + k] += std::abs(weights[i] * f[k]);
      }
    }
  }
  return r;
}

TEST(CouplingConsistency, ResultsDoNotDependOnTheNumberOfFluidRanks) {
  // Nodes on a ring plus nodes exactly on mesh vertices and edges, where the ownership rule acts.
  std::vector<double> x = ring_points(120);
  for (int i = 1; i < 8; ++i) {  // interior ones: the nodes move during the run
    x.push_back(i / 8.0);
    x.push_back(0.5);
    x.push_back(0.5);
    x.push_back(i / 16.0);
  }
  const RunOptions o = moving_ring();
  const RunResult r = run_coupling(transport_settings(TransportKind::split), o, x);
  const common::Mesh mesh = fsi::common::box_mesh({.dim = 2, .cells = {o.cells, o.cells, 1}});
  for (int step = 0; step < o.steps; ++step) {
    const Reference ref = reference_transfer(mesh, r.positions[step], step, o);
    EXPECT_EQ(r.interpolated[step], ref.interpolated) << "step " << step << ": not bitwise";
    for (std::size_t i = 0; i < ref.force.size(); ++i) {
      // Partial sums added in another order (local cells, then the halo sum): round-off only.
      EXPECT_NEAR(r.fluid_force[step][i], ref.force[i], 8 * eps * ref.force_magnitude[i])
          << "step " << step << " fluid value " << i;
    }
  }
}

TEST(CouplingConsistency, MpmdWithoutPartnerSaysSo) {
  // This test binary is a single program: MPI_APPNUM is 0 on every rank.
  TransportSettings t;
  t.kind = TransportKind::mpmd;
  const std::string error = error_text([&] { Participant me(MPI_COMM_WORLD, world().side, t); });
  EXPECT_NE(error.find("this MPI job runs only one program"), std::string::npos) << error;
  EXPECT_NE(error.find("mpirun -np Nf fluid fluid.yaml : -np Ns solid solid.yaml"),
            std::string::npos)
      << error;
  t.kind = TransportKind::split;
  const std::string one_sided = error_text([&] { Participant me(MPI_COMM_WORLD, Side::fluid, t); });
  EXPECT_NE(one_sided.find("every rank of this MPI job is a fluid rank"), std::string::npos)
      << one_sided;
}

TEST(CouplingConsistency, APartnerThatNeverArrivesIsATimeout) {
  for (const TransportKind kind : {TransportKind::mpi_port, TransportKind::socket}) {
    const TransportSettings t = transport_settings(kind, 1.0);
    // Only one side starts; the other group waits at the barrier.
    for (const Side alone : {Side::fluid, Side::solid}) {
      std::string error;
      if (world().side == alone) {
        error = error_text([&] { Participant me(world().side_comm, alone, t); });
        // The fluid withdraws its address file when nobody came: nothing for the next case to find.
        EXPECT_FALSE(std::filesystem::exists(t.address_file));
      }
      MPI_Barrier(MPI_COMM_WORLD);
      if (world().side != alone)
        continue;
      if (alone == Side::solid) {
        EXPECT_NE(error.find("no coupling address file appeared within 1 s"), std::string::npos)
            << error;
      } else if (kind == TransportKind::mpi_port) {
        EXPECT_NE(error.find("no solid program connected within 1 s"), std::string::npos) << error;
      } else {
        EXPECT_NE(error.find("timed out after 1 s waiting for the solid to connect"),
                  std::string::npos)
            << error;
      }
    }
  }
}

TEST(CouplingConsistency, AStaleAddressFileIsRecognised) {
  const TransportSettings t = transport_settings(TransportKind::mpi_port, 1.0);
  if (world().side == Side::solid) {
    if (world().rank == world().num_fluid) {
      char host[256] = {};
      gethostname(host, sizeof(host) - 1);
      std::ofstream(t.address_file) << "fsi-coupler-address 1\ntransport mpi-port\nport_name x\n"
                                    << "pid 99999999\nhostname " << host << "\nwritten 0\n";
    }
    const std::string error =
        error_text([&] { Participant me(world().side_comm, Side::solid, t); });
    EXPECT_NE(error.find("is stale (pid 99999999 on host"), std::string::npos) << error;
    if (world().rank == world().num_fluid)
      std::filesystem::remove(t.address_file);
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

}  // namespace
}  // namespace fsi::coupler::test
