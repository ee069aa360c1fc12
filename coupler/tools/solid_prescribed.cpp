// solid-prescribed: a second solid program, written only against the coupler's public header
// (fsi/coupler/solid_coupling.hpp), with no elasticity: its nodes follow a rigid rotation given in
// YAML (read by the config layer, fsi/common/config_block.hpp), and it applies a constant force. It
// shows that another solid code slots in unchanged.
//
//   solid-prescribed scene.yaml
//
//   dim: 2                      # 2 or 3 (3D: a ring in the plane z = centre z, rotating about z)
//   nodes: 64
//   center: [0.5, 0.5]
//   radius: 0.2
//   angular_velocity: 3.0       # rad per unit time
//   total_force: [0.0, -1.0]    # split equally over the nodes
//   dt: 0.01
//   steps: 5
//   transport: {kind: mpmd}     # coupler/coupling_config.hpp, as the solid program's
//   expect_linear_velocity:     # optional: check u~ = b + step * b_per_step + A x
//     A: [0.5, -1.25, 2.0, 0.125]   # row by row
//     b: [0.1, -0.2]
//     b_per_step: 0.1
//     tolerance: 1e-13
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include "fsi/common/config_document.hpp"
#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "fsi/coupler/coupling_config.hpp"
#include "fsi/coupler/solid_coupling.hpp"
#include "program_support.hpp"

namespace fc = fsi::coupler;
namespace config = fsi::common::config;

namespace {

/// The optional check of the received velocity against a linear field.
struct ExpectedVelocity {
  std::vector<double> A;  ///< dim x dim, row-major
  std::vector<double> b;
  double b_per_step = 0.0;
  double tolerance = 0.0;
};

/// The scene file (header comment); errors name file:line:column and the key.
struct Scene {
  int dim = 2;
  int nodes = 0;
  std::vector<double> center, total_force;
  double radius = 0.0, angular_velocity = 0.0, dt = 0.0;
  int steps = 0;
  fc::TransportSettings transport;
  std::optional<ExpectedVelocity> expect;
};

std::vector<double> vector_of(config::Block b, const char* key, std::size_t size, const char* doc) {
  return b.get<std::vector<double>>(key).doc(doc).size(size).required();
}

Scene read_scene(config::Block b) {
  Scene s;
  s.dim = b.get<int>("dim").doc("2 or 3").min(2).max(3).required();
  const auto dim = static_cast<std::size_t>(s.dim);
  s.nodes = b.get<int>("nodes").doc("nodes on the ring").min(1).required();
  s.center = vector_of(b, "center", dim, "centre of the ring");
  s.radius = b.get<double>("radius").doc("radius of the ring").positive().required();
  s.angular_velocity = b.get<double>("angular_velocity").doc("rad per unit time").required();
  s.total_force = vector_of(b, "total_force", dim, "split equally over the nodes");
  s.dt = b.get<double>("dt").doc("time step").positive().required();
  s.steps = b.get<int>("steps").doc("number of steps").min(0).required();
  s.transport = fc::read_transport_settings(
      b.block("transport").doc("how to reach the fluid program").or_empty());
  if (auto e = b.block("expect_linear_velocity")
                   .doc("check u~ = b + step * b_per_step + A x")
                   .optional()) {
    ExpectedVelocity x;
    x.A = vector_of(*e, "A", dim * dim, "the matrix A, row by row");
    x.b = vector_of(*e, "b", dim, "the vector b");
    x.b_per_step = e->get<double>("b_per_step").doc("growth of b per step").required();
    x.tolerance = e->get<double>("tolerance").doc("max |u~ - u_expected|").positive().required();
    s.expect = std::move(x);
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  return fc::tools::run_program("solid-prescribed", argc, argv, [&](auto& participant) {
    FSI_CHECK(argc == 2, "usage: solid-prescribed scene.yaml");
    const auto doc = config::Document::from_file(argv[1]);
    const config::Block root = doc.root("solid-prescribed");
    const Scene scene = read_scene(root);
    root.finish();
    const int dim = scene.dim;
    const std::int64_t n = scene.nodes;
    const double dt = scene.dt;

    participant =
        std::make_unique<fc::Participant>(MPI_COMM_WORLD, fc::Side::solid, scene.transport);
    const MPI_Comm comm = participant->comm();
    const int rank = fsi::common::comm_rank(comm), size = fsi::common::comm_size(comm);
    std::vector<std::int64_t> ids;
    for (std::int64_t id = rank; id < n; id += size) ids.push_back(id);
    fc::SolidCouplingSettings settings;
    settings.program_name = "solid-prescribed";
    settings.shared.set("dt", dt);
    fc::SolidCoupling coupling(*participant, dim, ids, settings);

    const std::optional<ExpectedVelocity>& expect = scene.expect;
    std::vector<double> x(ids.size() * dim), f(ids.size() * dim), u(ids.size() * dim);
    double worst = 0;
    for (int step = 0; step < scene.steps; ++step) {
      // A rigid rotation about the centre (the z axis in 3D).
      const double angle = scene.angular_velocity * dt * step;
      for (std::size_t i = 0; i < ids.size(); ++i) {
        const double phi = 2 * M_PI * static_cast<double>(ids[i]) / static_cast<double>(n) + angle;
        x[i * dim + 0] = scene.center[0] + scene.radius * std::cos(phi);
        x[i * dim + 1] = scene.center[1] + scene.radius * std::sin(phi);
        if (dim == 3)
          x[i * dim + 2] = scene.center[2];
        for (int k = 0; k < dim; ++k)
          f[i * dim + k] = scene.total_force[k] / static_cast<double>(n);
      }
      coupling.send(x, f);
      coupling.receive_velocities(u);
      if (!expect)
        continue;
      for (std::size_t i = 0; i < ids.size(); ++i) {
        for (int k = 0; k < dim; ++k) {
          double exact = expect->b[k] + expect->b_per_step * step;
          for (int j = 0; j < dim; ++j) exact += expect->A[k * dim + j] * x[i * dim + j];
          worst = std::max(worst, std::abs(u[i * dim + k] - exact));
        }
      }
    }
    coupling.finalize();
    MPI_Allreduce(MPI_IN_PLACE, &worst, 1, MPI_DOUBLE, MPI_MAX, comm);
    if (expect) {
      FSI_CHECK(worst <= expect->tolerance,
                "solid-prescribed: max |u~ - u_expected| = " << worst << " exceeds the tolerance "
                                                             << expect->tolerance);
    }
    if (rank == 0) {
      std::printf(
          "solid-prescribed: %d steps, %lld nodes on %d ranks, max |u~ - u_expected| = "
          "%.3g\n",
          scene.steps, static_cast<long long>(n), size, worst);
    }
  });
}
