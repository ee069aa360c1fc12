#pragma once
// Private: the volume kernels of SolidModel for one dimension (tri6 in 2D, tet10 in 3D).
//
// Per cell and quadrature point the reference gradients G = dW/dX and the weight w |det J_0| are
// computed once (the reference configuration never changes); each evaluation then only forms
//   F = I + d_e G                 (deformation gradient, d_e: the cell's nodal displacements)
//   P^T = F S                     (first Piola-Kirchhoff stress, Oks et al. 2022, eq. 33)
//   f_e += w F S G^T              (Oks et al. 2022, eq. 39)
//   K_e += w (B^T D B + G S G^T (x) I)   (material and geometric tangent)
// where B_a maps the nodal variation of node a to the Voigt variation of E: dE = sym(F^T grad dw).
#include <memory>
#include <vector>

#include "fsi/common/basis.hpp"
#include "solid_model_base.hpp"

namespace fsi::solid {

template <int Dim>
struct SolidModel::Impl final : SolidModel::Base {
  using Basis = fsi::common::LagrangeBasis<Dim, 2>;
  static constexpr int NN = Basis::num_nodes;
  static constexpr int V = voigt_size<Dim>;
  using Gradients = Eigen::Matrix<double, NN, Dim>;
  using Tensor = Eigen::Matrix<double, Dim, Dim>;
  using CellField = Eigen::Matrix<double, Dim, NN>;
  using CellMatrix = Eigen::Matrix<double, Dim * NN, Dim * NN>;

  Impl(const fsi::common::Mesh& mesh, const Material& material, double density,
       const BoundaryConditions& conditions);

  void internal_force(std::span<const double> d, std::span<double> f_int,
                      SparseMatrix* K) const override;
  double strain_energy(std::span<const double> d) const override;
  VolumeStatistics volume_statistics(std::span<const double> d) const override;
  void nodal_stress_fields(std::span<const double> d, std::span<double> von_mises,
                           std::span<double> jacobian) const override;

 private:
  int num_points_ = 0;
  std::vector<Gradients> gradients_;  ///< [c * num_points_ + q]: dW/dX at the point
  std::vector<double> weights_;       ///< [c * num_points_ + q]: w_q |det J_0|

  CellField gather(std::span<const double> field, std::int32_t c) const;
  Tensor deformation_gradient(const CellField& de, const Gradients& G, std::int32_t c,
                              std::span<const double> d) const;
  void scatter_matrix(std::int32_t c, const CellMatrix& Ke, SparseMatrix& K) const;
  [[noreturn]] void throw_inverted(std::int32_t c, double J, std::span<const double> d) const;
};

extern template struct SolidModel::Impl<2>;
extern template struct SolidModel::Impl<3>;

}  // namespace fsi::solid
