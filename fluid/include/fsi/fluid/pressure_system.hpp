#pragma once
// The pressure Poisson problem of the projection (Oks et al. 2022, eqs. 19 and 22, L of eq. 24) on
// a distributed mesh: builds the SPD matrix of the free pressure nodes once, in rank-contiguous
// global numbering, and solves it every stage with the chosen PressureSolver.
//
//   K_p Phi = rhs  with  Phi = Phi_D on outlet nodes,  K_p = -L,
//
// Outlet nodes are eliminated (their rows become identity, their columns move to the right-hand
// side); without any outlet the Laplacian is singular (Phi is defined up to a constant): the
// right-hand side is made compatible (its sum removed, weighted by the lumped mass) and the owned
// node of lowest global index on the lowest rank is pinned to zero.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "fsi/common/distributed_mesh.hpp"
#include "fsi/common/halo_exchange.hpp"
#include "fsi/fluid/boundary_state.hpp"
#include "fsi/fluid/p1_operators.hpp"
#include "fsi/fluid/pressure_solver.hpp"

namespace fsi::fluid {

class PressureSystem {
 public:
  /// @note Collective. Assembles K_p, routes ghost-row contributions to the owners, eliminates the
  /// Dirichlet nodes and builds the solver (factorisation / AMG set-up happens here, once).
  PressureSystem(const common::DistributedMesh& mesh, const P1Operators& ops,
                 const BoundaryState& bcs, std::span<const double> lumped_mass,
                 common::HaloExchange& halo, const PressureSolverSettings& settings);

  /// @brief Solve K_p Phi = rhs. `rhs` holds this rank's unassembled cell contributions on local
  /// nodes (it is reverse-summed here and overwritten); `phi` (local nodes) holds the initial guess
  /// on entry and the solution on exit, ghosts included; phi_dirichlet the outlet values (local
  /// nodes; read at outlet nodes only). @note Collective.
  void solve(std::span<double> rhs, std::span<const double> phi_dirichlet, std::span<double> phi);

  const PressureSolver& solver() const { return *solver_; }
  bool pinned() const { return pinned_; }
  std::int64_t num_global_rows() const { return num_global_rows_; }

 private:
  const common::DistributedMesh& mesh_;
  const P1Operators& ops_;
  common::HaloExchange& halo_;
  std::vector<char> fixed_;  ///< local nodes whose Phi is prescribed (outlets, pinned node)
  std::vector<double> mass_;
  bool pinned_ = false;
  std::int64_t num_global_rows_ = 0;
  std::unique_ptr<PressureSolver> solver_;
  std::vector<double> lifting_, b_owned_, x_owned_;
};

}  // namespace fsi::fluid
