#pragma once
// The discrete solid (Oks et al. 2022, §2.2.2): a tri6 (2D, plane strain) or tet10 (3D) mesh in its
// reference configuration, a hyperelastic material, the reference density rho_0 and the boundary
// conditions. It evaluates, for a nodal displacement vector d, the terms of the semi-discrete
// equation of motion  M d'' + f_int(d) = f_ext(d)  (Oks et al. 2022, eq. 37):
//   * f_int^A_i = (dW^A/dX_k, P_ki)  with P = S F^T the nominal stress (eqs. 33, 39);
//   * f_ext = (W^A, rho_0 b) + traction + follower pressure (eq. 40 and boundary_conditions.hpp);
//   * the consistent tangent K = d(f_int - f_ext)/dd = material part (B^T D B) + geometric part
//     (grad W^A . S . grad W^B) - load stiffness of the follower pressure;
//   * the consistent mass M^AB_ij = (W^B, W^A) delta_ij (eq. 38) and a lumped (HRZ) mass;
//   * the elastic energy  int psi(C) dV  (eq. 34 for Neo-Hookean).
//
// Vectors are node-major: d[dim * node + k]. Every node carries `dim` unknowns; prescribed
// (Dirichlet) unknowns stay in the system with their rows and columns replaced by the identity so
// that the Newton increment there is zero and the matrix keeps its symmetry.
//
// Quadrature: the degree-4 rule of the cell (common/quadrature.hpp). For St Venant-Kirchhoff on
// straight-sided cells the internal force (P : grad W is a polynomial of degree 4) and the
// consistent mass (W^A W^B, degree 4) are then exact; Neo-Hookean is not polynomial and degree 4 is
// the usual choice for P2 elements (its error is far below the discretisation error).
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "fsi/common/error.hpp"
#include "fsi/common/mesh.hpp"
#include "fsi/solid/boundary_conditions.hpp"
#include "fsi/solid/linear_solver.hpp"
#include "fsi/solid/material.hpp"

namespace fsi::solid {

/// @brief Thrown when the deformation gradient has det F <= 0 at a quadrature point: the element is
/// inverted (or degenerate). The message names the cell, its current centroid and J.
class InvertedElementError : public fsi::common::Error {
 public:
  InvertedElementError(const std::string& what, std::int32_t cell, double jacobian)
      : fsi::common::Error(what), cell_(cell), jacobian_(jacobian) {}
  std::int32_t cell() const { return cell_; }
  double jacobian() const { return jacobian_; }

 private:
  std::int32_t cell_;
  double jacobian_;
};

/// @brief The discrete solid: evaluates forces, tangents, masses and energies for a displacement.
/// The body's volume change (SolidModel::volume_statistics).
struct VolumeStatistics {
  double volume_ratio = 1.0;  ///< |Omega| / |Omega_0|
  double j_min = 1.0;         ///< smallest det F at a quadrature point
  double j_max = 1.0;         ///< largest det F at a quadrature point
};

class SolidModel {
 public:
  /// @brief Set the model up and check its input, before any step:
  /// the mesh must be tri6 or tet10 (a P1 mesh is refused: re-mesh with order 2), every tag named
  /// by the boundary conditions must exist in the mesh, at least one Dirichlet condition must be
  /// given unless `allow_floating` (FSI mode, dynamics), density > 0, and no reference cell is
  /// inverted. Throws fsi::common::Error naming the mesh file and what is wrong.
  SolidModel(const fsi::common::Mesh& mesh, const Material& material, double density,
             const BoundaryConditions& conditions, bool allow_floating = false);
  ~SolidModel();
  SolidModel(SolidModel&&) noexcept;
  SolidModel& operator=(SolidModel&&) noexcept;

  int dim() const;
  std::int32_t num_nodes() const;
  std::int32_t num_cells() const;
  std::int32_t num_dofs() const;
  const fsi::common::Mesh& mesh() const;
  const Material& material() const;
  double density() const;
  /// Size of the body: diagonal of the reference bounding box (m). Scales tolerances.
  double length_scale() const;
  /// mu * length_scale^(dim-1): the force scale of the body (N, per unit depth in 2D).
  double force_scale() const;

  /// False when a follower pressure makes the tangent unsymmetric (then LU, not Cholesky).
  bool symmetric_tangent() const;

  /// 1 for each prescribed (Dirichlet) unknown, 0 for a free one.
  const std::vector<char>& prescribed() const;
  /// Set the prescribed unknowns of d to load_factor * their value; free ones are left alone.
  void apply_prescribed(double load_factor, std::span<double> d) const;

  /// @brief f_int(d) (Oks et al. 2022, eq. 39). Throws InvertedElementError when det F <= 0.
  void internal_force(std::span<const double> d, std::span<double> f_int) const;
  /// @brief load_factor * f_ext(d) (Oks et al. 2022, eq. 40 plus follower pressure on the current
  /// surface).
  void external_force(std::span<const double> d, double load_factor, std::span<double> f_ext) const;
  /// @brief Static residual r = f_int(d) - load_factor f_ext(d), zero on prescribed unknowns, and,
  /// when K is not null, the consistent tangent dr/dd in K (pattern of make_matrix(); prescribed
  /// rows and columns identity). Throws InvertedElementError when det F <= 0.
  void residual(std::span<const double> d, double load_factor, std::span<double> r,
                SparseMatrix* K) const;
  /// @brief Elastic energy int_Omega0 psi dV (J, per unit depth in 2D).
  double strain_energy(std::span<const double> d) const;
  /// @brief Volume change of the body in the state d: |Omega| / |Omega_0| = int J dV0 / int dV0,
  /// and the smallest and largest det F at the quadrature points. An immersed solid moves with the
  /// incompressible fluid and should keep J = 1 (seed sec. 3.1); how far it drifts is the
  /// volume-conservation error of the coupling. Throws nothing: det F <= 0 shows in j_min.
  VolumeStatistics volume_statistics(std::span<const double> d) const;
  /// @brief Potential of the dead loads at full load: f_ext . d for body force and tractions (J).
  /// Follower pressure is not conservative in general and is not included.
  double dead_load_work(std::span<const double> d) const;

  /// @brief A zero matrix with the sparsity pattern shared by the tangent and the mass.
  SparseMatrix make_matrix() const;
  /// @brief The consistent mass (eq. 38), unmodified by Dirichlet conditions.
  const SparseMatrix& consistent_mass() const;
  /// @brief K += c M on the free-free entries only (keeps the identity rows of prescribed
  /// unknowns).
  void add_scaled_mass(double c, SparseMatrix& K) const;
  /// @brief y = M x with the consistent mass.
  void mass_times(std::span<const double> x, std::span<double> y) const;
  /// @brief Lumped mass per unknown (HRZ: diagonal of M scaled to the element mass; the row-sum
  /// lumping of quadratic simplices gives zero or negative corner masses and is not used).
  const std::vector<double>& lumped_mass() const;
  /// Total mass rho_0 |Omega_0| (kg, per unit depth in 2D).
  double total_mass() const;

  /// @brief Nodal averages of the von Mises stress (eq. 56, Cauchy stress) and of J = det F over
  /// the cells around each node, evaluated at the nodes of each cell. Does not throw on det F <= 0
  /// at a node (an output, not a step): J shows it, and von Mises averages the cells where det F
  /// > 0 there (0 if none).
  void nodal_stress_fields(std::span<const double> d, std::span<double> von_mises,
                           std::span<double> jacobian) const;

  /// Implementation details (defined in src/): the shared data and the kernels by dimension.
  struct Base;
  template <int Dim>
  struct Impl;

 private:
  std::unique_ptr<Base> base_;
};

}  // namespace fsi::solid
