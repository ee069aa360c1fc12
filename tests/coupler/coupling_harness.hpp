#pragma once
// One MPI job split into a fluid group and a solid group (preCICE style), and a coupling run with
// fake fields written once and run over every transport. Group sizes come from the environment
// (FSI_COUPLER_FLUID_RANKS, FSI_COUPLER_SOLID_RANKS; set per test in CMakeLists.txt).
#include <mpi.h>

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "fsi/coupler/coupler.hpp"

namespace fsi::coupler::test {

/// @brief This rank's place in the split job.
struct World {
  Side side = Side::fluid;
  MPI_Comm side_comm = MPI_COMM_NULL;  ///< the ranks of this side
  int num_fluid = 0;
  int num_solid = 0;
  int rank = 0;  ///< in MPI_COMM_WORLD
};

/// @brief The split of MPI_COMM_WORLD (first num_fluid ranks fluid, the rest solid); made once.
const World& world();

/// @brief Transport settings for one test: a fresh address file name (agreed over the world) and
/// short timeouts.
TransportSettings transport_settings(TransportKind kind, double timeout = 30.0);

/// @brief Connect this rank's side over the given transport (collective over the world).
std::unique_ptr<Participant> connect(const TransportSettings& transport);

/// @brief What the fake programs do in a run.
struct RunOptions {
  int dim = 2;
  int cells = 8;  ///< per direction, on the box [0, 1]^dim
  int steps = 1;
  double dt = 0.0;  ///< solid nodes move by dt * u~ between steps (0: fixed)
  /// Fluid velocity at x and step n (component k written to u[k]); default: a linear field.
  std::function<void(const double* x, int step, double* u)> velocity;
  /// Solid force on node id at x (dim values); default: a smooth pseudo-random field.
  std::function<void(std::int64_t id, const double* x, double* f)> force;
  FluidCouplingSettings fluid;
  SolidCouplingSettings solid;
};

/// @brief Everything a run produced, identical on every rank of the world afterwards.
struct RunResult {
  std::vector<std::vector<double>> interpolated;  ///< per step: u~ at the N solid nodes (dim each)
  std::vector<std::vector<double>> positions;     ///< per step: solid positions sent
  std::vector<std::vector<double>> fluid_force;   ///< per step: spread force, global fluid nodes
  std::vector<int> owner_count;                   ///< per solid node, last step: owning ranks
  std::vector<double> ju_f;   ///< per step: <J u, f> = sum_A u~_A . f_A (solid side)
  std::vector<double> u_jtf;  ///< per step: <u, J^T f> = sum_b u_b . F_b (fluid, owned nodes)
  std::vector<double> scale;  ///< per step: sum_A |u~_A| |f_A|, the size of the inner products
};

/// @brief The linear velocity field the default run uses: u_k = b_k + sum_j A_kj x_j + step/10.
void linear_velocity(int dim, const double* x, int step, double* u);

/// @brief Run both fake programs over transport with solid nodes at solid_x (N*dim values, the
/// same on every rank; node id i at solid_x[dim*i..]). Collective over the world.
RunResult run_coupling(const TransportSettings& transport, const RunOptions& options,
                       const std::vector<double>& solid_x);

/// @brief Run f and return the text of the fsi::common::Error it throws ("" when none).
std::string error_text(const std::function<void()>& f);

}  // namespace fsi::coupler::test
