#pragma once
// Where the immersed solid meets the fluid: at its nodes (Oks et al. 2022, eqs. 49-52, Algorithm
// 1), or at the quadrature points of its cells (the immersed finite-element coupling of Griffith &
// Luo 2017, ref. [64] of Oks et al. 2022).
//
// nodes (the scheme of Oks et al. 2022): the fluid velocity is interpolated at the solid nodes,
// u~_A = J u
//   (eq. 49), and the nodal forces f_A are spread from the nodes with S = J^T (eq. 52).
//
// quadrature: the fluid velocity is interpolated at the points x_q = sum_A N_A(xi_q) x_A of a
//   quadrature rule on every solid cell, and the solid's nodal velocity is its L2 projection onto
//   the solid's own P2 space,
//     M v = b,    b_A = sum_q w_q rho_0 N_A(X_q) u(x_q),    (M: the consistent mass, eq. 38)
//   so that a velocity field the solid can represent is reproduced exactly, and one it cannot (the
//   fluid's P1 kinks, finer than the solid's cells when the solid is as coarse as the fluid) is
//   taken in its best L2 approximation rather than sampled node by node. The forces are spread
//   with the exact transpose of that map: G = M^-1 f (the force density per unit mass), then
//     F_q = w_q rho_0 sum_A N_A(X_q) G_A    at x_q.
//   Power is the same on both sides, sum_q F_q . u(x_q) = G . b = f . v, so the scheme keeps the
//   energy identity of eqs. 51-52, and sum_q F_q = sum_A f_A (the total force is conserved,
//   because sum_B M_AB = int rho_0 N_A).
//
// The fluid does not know which is used: it sees a set of points with positions, and answers
// velocities and takes forces there (the coupler's protocol, solid_coupling.hpp). Arrays are
// point-major (dim values per point), like the nodal arrays of FsiSolid.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "fsi/solid/coupling_point_kind.hpp"
#include "fsi/solid/linear_solver.hpp"
#include "fsi/solid/solid_model.hpp"

namespace fsi::solid {

/// @brief The map between the solid's nodal arrays and the arrays at its coupling points.
class CouplingPoints {
 public:
  /// @brief quadrature_degree: the degree of the cell rule (common/quadrature.hpp) whose points
  /// couple (kind quadrature only; >= 4 keeps b exact for P2 velocity fields on straight cells).
  /// Throws fsi::common::Error when the degree is not tabulated.
  CouplingPoints(const SolidModel& model, CouplingPointKind kind, int quadrature_degree = 4);
  ~CouplingPoints();
  CouplingPoints(CouplingPoints&&) noexcept;
  CouplingPoints& operator=(CouplingPoints&&) noexcept;

  CouplingPointKind kind() const { return kind_; }
  int dim() const { return dim_; }
  /// Number of coupling points: the nodes, or cells x points of the rule.
  std::int64_t num_points() const { return num_points_; }
  /// Points per cell of the rule (0 for kind nodes).
  int points_per_cell() const { return points_per_cell_; }

  /// @brief Positions of the points from the nodal positions x_A (dim per node).
  void positions(std::span<const double> node_positions, std::span<double> point_positions) const;
  /// @brief The solid's nodal velocity from the fluid velocity at the points (the projection above;
  /// a copy for kind nodes).
  void nodal_velocity(std::span<const double> point_velocity, std::span<double> node_velocity);
  /// @brief The forces at the points from the nodal forces f_A (the transpose of
  /// nodal_velocity(); a copy for kind nodes).
  void point_forces(std::span<const double> node_forces, std::span<double> point_forces);

 private:
  /// b = sum_q w_q rho_0 N_A(X_q) u_q (the transpose of the interpolation at the points).
  void gather(std::span<const double> point_values, std::span<double> node_values) const;
  /// u_q = w_q rho_0 sum_A N_A(X_q) g_A (scaled interpolation at the points).
  void scatter(std::span<const double> node_values, std::span<double> point_values) const;

  CouplingPointKind kind_;
  int dim_ = 0;
  int nodes_per_cell_ = 0;
  int points_per_cell_ = 0;
  std::int64_t num_points_ = 0;
  std::int32_t num_nodes_ = 0;
  const std::int32_t* cells_ = nullptr;      ///< the mesh's cell-node table (nodes_per_cell_ each)
  std::vector<double> shape_;                ///< N_A(xi_q), nodes_per_cell_ per point of the rule
  std::vector<double> weight_;               ///< w_q rho_0 |det J0| per coupling point
  std::vector<double> rhs_, force_density_;  ///< work arrays (dim per node): b, and G = M^-1 f
  LinearSolver mass_solver_;                 ///< the consistent mass, factored once
};

}  // namespace fsi::solid
