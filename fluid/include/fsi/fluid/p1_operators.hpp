#pragma once
// The fluid's P1 (tri3 / tet4) element kernels, matrix-free over the owned cells of a local mesh.
//
// P1 shape-function gradients are constant on a cell, so each cell stores its volume |e| and the
// gradients grad N_a (a = 0..d) once; every operator below is then a few multiply-adds per cell,
// with all integrals exact (no quadrature points):
//   int_e N_a       = |e| / (d+1)
//   int_e N_a N_b   = |e| (1 + delta_ab) / ((d+1)(d+2))
//
// Each add_* function adds this rank's cell contributions into a local nodal array (owned and ghost
// nodes). The caller completes the sum with HaloExchange::reverse_sum (owners then hold the total)
// and, when ghosts need it, forward(). Arrays are node-major: v[dim*a + i].
#include <cstdint>
#include <span>
#include <vector>

#include "fsi/common/mesh.hpp"
#include "fsi/fluid/operator_forms.hpp"

namespace fsi::fluid {

/// @brief A sparse matrix pattern in local node numbering (CSR over local rows), assembled from the
/// owned cells: rows of ghost nodes hold this rank's partial contributions only.
struct LocalCsr {
  std::vector<std::int32_t> offsets{0};  ///< size num_rows + 1
  std::vector<std::int32_t> columns;     ///< sorted within each row
  std::vector<double> values;
};

class P1Operators {
 public:
  /// @brief Precompute |e| and grad N_a of the first num_cells cells of `mesh` (its owned cells).
  /// Throws fsi::common::Error (naming the mesh file, the cell and its centroid) for a cell that is
  /// not tri3/tet4 or has a non-positive volume.
  P1Operators(const common::Mesh& mesh, std::int32_t num_cells);

  int dim() const { return dim_; }
  std::int32_t num_cells() const { return num_cells_; }
  std::int32_t num_nodes() const { return num_nodes_; }
  const std::int32_t* cell(std::int32_t c) const { return cells_.data() + nv_ * c; }
  double volume(std::int32_t c) const { return volume_[c]; }
  /// grad N_a of cell c: gradients(c)[dim*a + k] = d N_a / d x_k.
  const double* gradients(std::int32_t c) const { return grad_.data() + nv_ * dim_ * c; }

  /// @brief Diagonal (lumped) mass, M_a = sum_e |e| / (d+1) (Oks et al. 2022, eq. 11, row-summed).
  void add_lumped_mass(std::span<double> mass) const;

  /// @brief out -= K(u) u with K = K_conv + K_visc (Oks et al. 2022, eqs. 12–14) in the EMAC form
  /// (eq. 7):
  ///   (C(u), N_a) = ( 2 eps(u) u + (div u) u , N_a ) - ( grad I_h(|u|^2 / 2) , N_a ),
  ///   viscous   nu (grad u, grad N_a)  or  2 nu (eps(u), eps(N_a e_i))  (ViscousForm).
  /// The kinetic-energy gradient is taken of the P1 interpolant of |u|^2/2, so that it is a
  /// discrete gradient like the pressure's and the solved pressure stays the physical one (see
  /// docs/fluid.md). u must hold valid values on ghost nodes.
  /// ConvectionForm::none leaves out the convective part (Stokes flow).
  void add_momentum_rhs(std::span<const double> u, double nu, ViscousForm form,
                        std::span<double> out,
                        ConvectionForm convection = ConvectionForm::emac) const;

  /// @brief out += G phi, (G phi)_{a,i} = -(phi_h, d N_a / d x_i) (Oks et al. 2022, eq. 15).
  void add_gradient(std::span<const double> phi, std::span<double> out) const;

  /// @brief out += D u, (D u)_a = (div u_h, N_a) (Oks et al. 2022, eq. 16).
  void add_divergence(std::span<const double> u, std::span<double> out) const;

  /// @brief out += K_p phi with (K_p)_ab = (grad N_a, grad N_b): the P1 Laplacian, L = -K_p
  /// (Oks et al. 2022, eq. 24), applied matrix-free.
  void add_laplacian(std::span<const double> phi, std::span<double> out) const;

  /// @brief The assembled K_p (local rows; ghost rows partial). Used by the pressure system.
  LocalCsr laplacian_matrix() const;

  /// @brief out_a += sum_e |e|/(d+1) curl u_e: the lumped-L2 vorticity numerator (divide by M_a).
  /// One component per node in 2D, three in 3D.
  void add_vorticity(std::span<const double> u, std::span<double> out) const;

  /// @brief Per-cell rate bounds for the explicit step limit: for each node, adds
  ///   conv_a += sum_e |e|/(d+1) |u|_e sum_b |grad N_b|_e   (|u|_e: max over the cell's nodes)
  /// (divide by M_a: a Gershgorin bound on the spectral radius of M^{-1} K_conv).
  void add_convective_rate(std::span<const double> u, std::span<double> out) const;

  /// @brief visc_a += sum_b |(K_p)_ab| over the cell contributions (times nu / M_a: a Gershgorin
  /// bound on the spectral radius of M^{-1} K_visc).
  void add_viscous_rate(std::span<double> out) const;

 private:
  int dim_ = 0;
  int nv_ = 0;  ///< vertices per cell, d + 1
  std::int32_t num_cells_ = 0;
  std::int32_t num_nodes_ = 0;
  std::vector<std::int32_t> cells_;
  std::vector<double> volume_;
  std::vector<double> grad_;
};

}  // namespace fsi::fluid
