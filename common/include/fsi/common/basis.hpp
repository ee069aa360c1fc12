#pragma once
// Lagrange P1 and P2 shape functions on the reference triangle and tetrahedron, and the
// isoparametric map built from them. Header-only: everything is fixed-size and inlined, because
// these run in the assembly and interpolation inner loops (no allocation per call).
//
// Reference simplices and coordinates xi: see quadrature.hpp. Barycentric coordinates
// l0 = 1 - sum_k xi_k, l_{k+1} = xi_k. The local node order is the one in mesh.hpp:
//   P1 triangle/tet:  N_i = l_i at vertex i
//   P2 vertices:      N_i = l_i (2 l_i - 1)
//   P2 edge (i,j):    N_ij = 4 l_i l_j, edges in the order of P2Edges below
//     triangle: e01 e12 e20;  tetrahedron: e01 e12 e20 e03 e23 e13
//
// Usage (P2 tetrahedron, one quadrature point):
//   using B = fsi::common::LagrangeBasis<3, 2>;
//   const B::NodeCoordinates X = fsi::common::gather_cell_coordinates<B>(mesh.x.data(),
//   mesh.cell(c)); const B::ReferenceGradients dN = B::reference_gradients(xi); const auto map =
//   fsi::common::IsoparametricMap<B>::evaluate(X, dN);   // J, det J, J^-1 const
//   B::PhysicalGradients dNdx = map.physical_gradients(dN);         // row a = grad N_a
#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <vector>

#include "fsi/common/error.hpp"
#include "fsi/common/quadrature.hpp"

namespace fsi::common {

/// @brief Local edges (pairs of local vertices) of the P2 simplices, in mesh.hpp's node order:
/// P2 node vertices_per_cell + e sits at the midpoint of edge e.
template <int Dim>
struct P2Edges;
template <>
struct P2Edges<2> {
  static constexpr int count = 3;
  static constexpr std::array<std::array<int, 2>, 3> vertices{{{0, 1}, {1, 2}, {2, 0}}};
};
template <>
struct P2Edges<3> {
  static constexpr int count = 6;
  static constexpr std::array<std::array<int, 2>, 6> vertices{
      {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {2, 3}, {1, 3}}};
};

/// @brief Lagrange basis of degree Degree (1 or 2) on the reference simplex of dimension Dim (2,
/// 3).
template <int Dim, int Degree>
struct LagrangeBasis {
  static_assert(Dim == 2 || Dim == 3, "simplices of dimension 2 or 3");
  static_assert(Degree == 1 || Degree == 2, "P1 or P2");

  static constexpr int dim = Dim;
  static constexpr int degree = Degree;
  static constexpr int num_vertices = Dim + 1;
  static constexpr int num_nodes = Degree == 1 ? Dim + 1 : (Dim + 1) * (Dim + 2) / 2;

  using Point = Eigen::Matrix<double, Dim, 1>;
  /// N_a(xi), one entry per node.
  using Values = Eigen::Matrix<double, num_nodes, 1>;
  /// Row a holds dN_a/dxi.
  using ReferenceGradients = Eigen::Matrix<double, num_nodes, Dim>;
  /// Row a holds dN_a/dx.
  using PhysicalGradients = Eigen::Matrix<double, num_nodes, Dim>;
  /// Column a holds the physical coordinates of node a.
  using NodeCoordinates = Eigen::Matrix<double, Dim, num_nodes>;

  /// @brief Shape-function values at reference point xi.
  static Values values(const Point& xi) {
    const Barycentric l = barycentric(xi);
    Values n;
    if constexpr (Degree == 1) {
      for (int i = 0; i < num_vertices; ++i) n[i] = l[i];
    } else {
      for (int i = 0; i < num_vertices; ++i) n[i] = l[i] * (2.0 * l[i] - 1.0);
      for (int e = 0; e < P2Edges<Dim>::count; ++e) {
        const auto& v = P2Edges<Dim>::vertices[e];
        n[num_vertices + e] = 4.0 * l[v[0]] * l[v[1]];
      }
    }
    return n;
  }

  /// @brief Reference gradients dN_a/dxi at xi (row a). Constant for P1.
  static ReferenceGradients reference_gradients(const Point& xi) {
    // dl_0/dxi = (-1,...,-1), dl_{k+1}/dxi = e_k.
    const Barycentric l = barycentric(xi);
    ReferenceGradients g;
    if constexpr (Degree == 1) {
      (void)l;
      g.row(0).setConstant(-1.0);
      g.template bottomRows<Dim>().setIdentity();
    } else {
      for (int i = 0; i < num_vertices; ++i) {
        g.row(i) = (4.0 * l[i] - 1.0) * barycentric_gradient(i);
      }
      for (int e = 0; e < P2Edges<Dim>::count; ++e) {
        const auto& v = P2Edges<Dim>::vertices[e];
        g.row(num_vertices + e) =
            4.0 * (l[v[1]] * barycentric_gradient(v[0]) + l[v[0]] * barycentric_gradient(v[1]));
      }
    }
    return g;
  }

  /// @brief Reference coordinates of node a (vertices, then edge midpoints).
  static Point node(int a) {
    Point p = Point::Zero();
    if (a < num_vertices) {
      if (a > 0)
        p[a - 1] = 1.0;
      return p;
    }
    const auto& v = P2Edges<Dim>::vertices[a - num_vertices];
    return 0.5 * (node(v[0]) + node(v[1]));
  }

 private:
  using Barycentric = Eigen::Matrix<double, Dim + 1, 1>;
  static Barycentric barycentric(const Point& xi) {
    Barycentric l;
    l[0] = 1.0 - xi.sum();
    l.template tail<Dim>() = xi;
    return l;
  }
  static Eigen::Matrix<double, 1, Dim> barycentric_gradient(int i) {
    Eigen::Matrix<double, 1, Dim> g;
    if (i == 0) {
      g.setConstant(-1.0);
    } else {
      g.setZero();
      g[i - 1] = 1.0;
    }
    return g;
  }
};

using P1Triangle = LagrangeBasis<2, 1>;
using P2Triangle = LagrangeBasis<2, 2>;
using P1Tetrahedron = LagrangeBasis<3, 1>;
using P2Tetrahedron = LagrangeBasis<3, 2>;

/// @brief Copy the coordinates of a cell's nodes out of a flat row-major array (Mesh::x layout,
/// Basis::dim per node) into a fixed-size matrix, column a = node cell_nodes[a]. For a P2 mesh,
/// gather_cell_coordinates<LagrangeBasis<d,1>> picks the vertices only.
template <class Basis>
typename Basis::NodeCoordinates gather_cell_coordinates(const double* x,
                                                        const std::int32_t* cell_nodes) {
  typename Basis::NodeCoordinates X;
  for (int a = 0; a < Basis::num_nodes; ++a) {
    const double* xa = x + static_cast<std::size_t>(cell_nodes[a]) * Basis::dim;
    for (int k = 0; k < Basis::dim; ++k) X(k, a) = xa[k];
  }
  return X;
}

/// @brief The isoparametric map x(xi) = sum_a X_a N_a(xi) of a P1 or P2 cell and its Jacobian
/// J = dx/dxi = X * dN/dxi.
template <class Basis>
struct IsoparametricMap {
  static constexpr int dim = Basis::dim;
  using Matrix = Eigen::Matrix<double, dim, dim>;

  Matrix jacobian;          ///< J_ij = dx_i/dxi_j
  Matrix inverse_jacobian;  ///< J^-1 (meaningless when det J == 0)
  double det_jacobian = 0;  ///< det J (> 0 for a positively oriented cell)

  /// @brief Physical point x(xi) of the cell with node coordinates X.
  static typename Basis::Point map(const typename Basis::NodeCoordinates& X,
                                   const typename Basis::Point& xi) {
    return X * Basis::values(xi);
  }

  /// @brief J, det J and J^-1 from the node coordinates and the reference gradients at a point.
  static IsoparametricMap evaluate(const typename Basis::NodeCoordinates& X,
                                   const typename Basis::ReferenceGradients& dN) {
    IsoparametricMap m;
    m.jacobian.noalias() = X * dN;
    m.det_jacobian = m.jacobian.determinant();
    m.inverse_jacobian = m.jacobian.inverse();  // closed form for fixed 2x2 / 3x3
    return m;
  }
  static IsoparametricMap evaluate(const typename Basis::NodeCoordinates& X,
                                   const typename Basis::Point& xi) {
    return evaluate(X, Basis::reference_gradients(xi));
  }

  /// @brief Physical gradients dN/dx = dN/dxi J^-1 (row a = grad N_a).
  typename Basis::PhysicalGradients physical_gradients(
      const typename Basis::ReferenceGradients& dN) const {
    typename Basis::PhysicalGradients g;
    g.noalias() = dN * inverse_jacobian;
    return g;
  }
};

/// @brief Shape-function values and reference gradients tabulated once at the points of a
/// quadrature rule, for assembly loops: allocate when built, never per cell.
template <class Basis>
struct BasisTabulation {
  std::vector<double> weights;                                ///< the rule's weights
  std::vector<typename Basis::Point> points;                  ///< the rule's points xi_q
  std::vector<typename Basis::Values> values;                 ///< N(xi_q)
  std::vector<typename Basis::ReferenceGradients> gradients;  ///< dN/dxi(xi_q)

  explicit BasisTabulation(const QuadratureRule& rule) {
    FSI_ASSERT(rule.dim == Basis::dim,
               "rule of dimension " << rule.dim << " for a basis of " << Basis::dim);
    const int nq = rule.num_points();
    weights = rule.weights;
    points.resize(nq);
    values.resize(nq);
    gradients.resize(nq);
    for (int q = 0; q < nq; ++q) {
      points[q] = Eigen::Map<const typename Basis::Point>(rule.point(q));
      values[q] = Basis::values(points[q]);
      gradients[q] = Basis::reference_gradients(points[q]);
    }
  }
  int num_points() const { return static_cast<int>(weights.size()); }
};

}  // namespace fsi::common
