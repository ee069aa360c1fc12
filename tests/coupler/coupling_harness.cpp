// Split-job coupling harness (coupling_harness.hpp).
#include "coupling_harness.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "fsi/common/box_mesh.hpp"
#include "fsi/common/distributed_mesh.hpp"
#include "fsi/common/error.hpp"

namespace fsi::coupler::test {
namespace {

int env_int(const char* name, int fallback) {
  const char* value = std::getenv(name);
  return value ? std::atoi(value) : fallback;
}

World make_world() {
  World w;
  int size = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &w.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  w.num_solid = env_int("FSI_COUPLER_SOLID_RANKS", size > 1 ? 1 : 0);
  w.num_fluid = env_int("FSI_COUPLER_FLUID_RANKS", size - w.num_solid);
  if (w.num_fluid + w.num_solid != size || w.num_fluid < 1 || w.num_solid < 1) {
    std::fprintf(stderr, "coupling tests: %d fluid + %d solid ranks do not make this job of %d\n",
                 w.num_fluid, w.num_solid, size);
    MPI_Abort(MPI_COMM_WORLD, 2);
  }
  w.side = w.rank < w.num_fluid ? Side::fluid : Side::solid;
  MPI_Comm_split(MPI_COMM_WORLD, w.side == Side::fluid ? 0 : 1, w.rank, &w.side_comm);
  return w;
}

void default_force(int dim, std::int64_t id, const double* x, double* f) {
  for (int k = 0; k < dim; ++k) {
    f[k] = std::sin(1.3 * static_cast<double>(id) + 0.7 * k) + 0.25 * x[k];
  }
}

void allreduce_sum(std::vector<double>& v) {
  MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_SUM,
                MPI_COMM_WORLD);
}

void run_fluid(Participant& me, const RunOptions& o, RunResult& r) {
  const int dim = o.dim;
  const common::Mesh global =
      fsi::common::box_mesh({.dim = dim, .cells = {o.cells, o.cells, o.cells}});
  const common::DistributedMesh mesh = common::distribute(global, me.comm());
  FluidCoupling coupling(me, mesh, o.fluid);
  const std::size_t n_local = static_cast<std::size_t>(mesh.num_local_nodes());
  std::vector<double> u(n_local * dim), force(n_local * dim);
  int step = 0;
  while (coupling.receive()) {
    for (std::size_t i = 0; i < n_local; ++i) {
      o.velocity(mesh.local.node(static_cast<std::int32_t>(i)), step, &u[i * dim]);
    }
    coupling.spread(force);
    double inner = 0;
    auto& global_force = r.fluid_force[step];
    for (std::int32_t i = 0; i < mesh.num_owned_nodes; ++i) {
      for (int k = 0; k < dim; ++k) {
        inner += u[i * dim + k] * force[i * dim + k];
        global_force[mesh.global_node[i] * dim + k] = force[i * dim + k];
      }
    }
    r.u_jtf[step] = inner;
    if (step + 1 == o.steps) {
      for (const std::int64_t id : coupling.owned_solid_nodes()) ++r.owner_count[id];
    }
    coupling.send_velocities(u);
    ++step;
  }
  coupling.finalize();
}

void run_solid(Participant& me, const RunOptions& o, const std::vector<double>& solid_x,
               RunResult& r) {
  const int dim = o.dim;
  const World& w = world();
  const int s = w.rank - w.num_fluid;
  const std::int64_t n = static_cast<std::int64_t>(solid_x.size()) / dim;
  std::vector<std::int64_t> ids;
  for (std::int64_t id = s; id < n; id += w.num_solid) ids.push_back(id);  // interleaved
  std::vector<double> x, f(ids.size() * dim), ut(ids.size() * dim);
  for (const std::int64_t id : ids) x.insert(x.end(), &solid_x[id * dim], &solid_x[id * dim] + dim);
  SolidCoupling coupling(me, dim, ids, o.solid);
  for (int step = 0; step < o.steps; ++step) {
    for (std::size_t i = 0; i < ids.size(); ++i) o.force(ids[i], &x[i * dim], &f[i * dim]);
    coupling.send(x, f);
    coupling.receive_velocities(ut);
    double inner = 0, scale = 0;
    for (std::size_t i = 0; i < ids.size(); ++i) {
      double uu = 0, ff = 0;
      for (int k = 0; k < dim; ++k) {
        inner += ut[i * dim + k] * f[i * dim + k];
        uu += ut[i * dim + k] * ut[i * dim + k];
        ff += f[i * dim + k] * f[i * dim + k];
        r.interpolated[step][ids[i] * dim + k] = ut[i * dim + k];
        r.positions[step][ids[i] * dim + k] = x[i * dim + k];
      }
      scale += std::sqrt(uu * ff);
    }
    r.ju_f[step] = inner;
    r.scale[step] = scale;
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += o.dt * ut[i];  // Algorithm 1, line 11
  }
  coupling.finalize();
}

}  // namespace

const World& world() {
  static const World w = make_world();
  return w;
}

TransportSettings transport_settings(TransportKind kind, double timeout) {
  static int counter = 0;
  long id[2] = {static_cast<long>(getpid()), counter++};
  MPI_Bcast(id, 2, MPI_LONG, 0, MPI_COMM_WORLD);  // one name for both sides
  TransportSettings t;
  t.kind = kind;
  t.address_file =
      (std::filesystem::temp_directory_path() /
       ("fsi_coupler_test_" + std::to_string(id[0]) + "_" + std::to_string(id[1]) + ".address"))
          .string();
  t.connect_timeout = timeout;
  t.exchange_timeout = timeout;
  return t;
}

std::unique_ptr<Participant> connect(const TransportSettings& transport) {
  const World& w = world();
  const MPI_Comm base = transport.kind == TransportKind::split ? MPI_COMM_WORLD : w.side_comm;
  return std::make_unique<Participant>(base, w.side, transport);
}

void linear_velocity(int dim, const double* x, int step, double* u) {
  constexpr double A[3][3] = {{0.5, -1.25, 0.75}, {2.0, 0.125, -0.5}, {-0.375, 1.5, 0.25}};
  constexpr double b[3] = {0.1, -0.2, 0.3};
  for (int k = 0; k < dim; ++k) {
    u[k] = b[k] + 0.1 * step;
    for (int j = 0; j < dim; ++j) u[k] += A[k][j] * x[j];
  }
}

RunResult run_coupling(const TransportSettings& transport, const RunOptions& options,
                       const std::vector<double>& solid_x) {
  RunOptions o = options;
  const int dim = o.dim;
  if (!o.velocity)
    o.velocity = [dim](const double* x, int step, double* u) { linear_velocity(dim, x, step, u); };
  if (!o.force)
    o.force = [dim](std::int64_t id, const double* x, double* f) { default_force(dim, id, x, f); };
  const std::size_t n_solid = solid_x.size() / dim;
  const std::size_t n_fluid = static_cast<std::size_t>(std::pow(o.cells + 1, dim));
  RunResult r;
  r.interpolated.assign(o.steps, std::vector<double>(n_solid * dim, 0.0));
  r.positions.assign(o.steps, std::vector<double>(n_solid * dim, 0.0));
  r.fluid_force.assign(o.steps, std::vector<double>(n_fluid * dim, 0.0));
  r.owner_count.assign(n_solid, 0);
  r.ju_f.assign(o.steps, 0.0);
  r.u_jtf.assign(o.steps, 0.0);
  r.scale.assign(o.steps, 0.0);
  {
    const auto me = connect(transport);
    if (world().side == Side::fluid) {
      run_fluid(*me, o, r);
    } else {
      run_solid(*me, o, solid_x, r);
    }
  }
  for (int step = 0; step < o.steps; ++step) {
    allreduce_sum(r.interpolated[step]);
    allreduce_sum(r.positions[step]);
    allreduce_sum(r.fluid_force[step]);
  }
  allreduce_sum(r.ju_f);
  allreduce_sum(r.u_jtf);
  allreduce_sum(r.scale);
  MPI_Allreduce(MPI_IN_PLACE, r.owner_count.data(), static_cast<int>(n_solid), MPI_INT, MPI_SUM,
                MPI_COMM_WORLD);
  return r;
}

std::string error_text(const std::function<void()>& f) {
  try {
    f();
  } catch (const common::Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace fsi::coupler::test
