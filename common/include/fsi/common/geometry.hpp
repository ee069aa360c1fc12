#pragma once
// Geometry of straight (P1) simplices: affine map and Jacobian, barycentric coordinates,
// point-in-simplex, volume and size measures. Header-only and allocation-free: the coupler's point
// location calls these once per (solid node, candidate fluid cell).
//
// Vertices are the columns of a Dim x (Dim+1) matrix, in mesh.hpp's vertex order. For a P2 cell
// the same functions apply to its vertices (its straight-sided P1 counterpart).
//
//   fsi::common::SimplexVertices<2> V = ...;             // or gather_cell_coordinates<P1Triangle>
//   const fsi::common::AffineSimplexMap<2> map(V);        // caches v0 and J^-1
//   if (map.contains(p, 1e-12)) { const auto l = map.barycentric(p); ... }
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace fsi::common {

template <int Dim>
using SimplexVertices = Eigen::Matrix<double, Dim, Dim + 1>;
template <int Dim>
using Barycentric = Eigen::Matrix<double, Dim + 1, 1>;

/// @brief Jacobian of the affine map x(xi) = v0 + J xi from the reference simplex: column k is
/// v_{k+1} - v_0.
template <int Dim>
Eigen::Matrix<double, Dim, Dim> simplex_jacobian(const SimplexVertices<Dim>& V) {
  return V.template rightCols<Dim>().colwise() - V.col(0);
}

/// @brief Signed volume (area in 2D) det J / Dim!: positive when the vertices are ordered
/// counter-clockwise (2D) or right-handed (3D).
template <int Dim>
double signed_simplex_volume(const SimplexVertices<Dim>& V) {
  constexpr double factorial = Dim == 2 ? 2.0 : 6.0;
  return simplex_jacobian<Dim>(V).determinant() / factorial;
}

/// @brief Unsigned volume (area in 2D).
template <int Dim>
double simplex_volume(const SimplexVertices<Dim>& V) {
  return std::abs(signed_simplex_volume<Dim>(V));
}

/// @brief Longest edge: the cell diameter h.
template <int Dim>
double simplex_diameter(const SimplexVertices<Dim>& V) {
  double h2 = 0;
  for (int i = 0; i < Dim + 1; ++i) {
    for (int j = i + 1; j < Dim + 1; ++j) h2 = std::max(h2, (V.col(i) - V.col(j)).squaredNorm());
  }
  return std::sqrt(h2);
}

/// @brief Shortest edge.
template <int Dim>
double simplex_min_edge_length(const SimplexVertices<Dim>& V) {
  double h2 = (V.col(0) - V.col(1)).squaredNorm();
  for (int i = 0; i < Dim + 1; ++i) {
    for (int j = i + 1; j < Dim + 1; ++j) h2 = std::min(h2, (V.col(i) - V.col(j)).squaredNorm());
  }
  return std::sqrt(h2);
}

/// @brief Radius of the inscribed circle/sphere, r = Dim |K| / |dK| (the size that limits an
/// explicit step: it goes to zero for slivers whose edges all look fine).
template <int Dim>
double simplex_inradius(const SimplexVertices<Dim>& V) {
  double boundary = 0;  // perimeter (2D) or surface area (3D)
  if constexpr (Dim == 2) {
    for (int i = 0; i < 3; ++i) boundary += (V.col((i + 1) % 3) - V.col((i + 2) % 3)).norm();
  } else {
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector3d a = V.col((i + 1) % 4), b = V.col((i + 2) % 4), c = V.col((i + 3) % 4);
      boundary += 0.5 * (b - a).cross(c - a).norm();
    }
  }
  return Dim * simplex_volume<Dim>(V) / boundary;
}

/// @brief Centroid (mean of the vertices).
template <int Dim>
Eigen::Matrix<double, Dim, 1> simplex_centroid(const SimplexVertices<Dim>& V) {
  return V.rowwise().mean();
}

/// @brief The affine map of a straight simplex with J^-1 cached, for repeated barycentric
/// coordinates and point-in-simplex tests against the same cell.
template <int Dim>
class AffineSimplexMap {
 public:
  using Point = Eigen::Matrix<double, Dim, 1>;

  explicit AffineSimplexMap(const SimplexVertices<Dim>& V)
      : origin_(V.col(0)), jacobian_(simplex_jacobian<Dim>(V)) {
    det_ = jacobian_.determinant();
    inverse_ = jacobian_.inverse();
  }

  double det_jacobian() const { return det_; }
  const Eigen::Matrix<double, Dim, Dim>& jacobian() const { return jacobian_; }

  /// @brief Reference coordinates xi = J^-1 (p - v0).
  Point reference_coordinates(const Point& p) const { return inverse_ * (p - origin_); }

  /// @brief Barycentric coordinates (l_0 .. l_Dim), summing to one; l_i is the weight of vertex i,
  /// so p = sum_i l_i v_i. Not finite for a degenerate simplex.
  Barycentric<Dim> barycentric(const Point& p) const {
    const Point xi = reference_coordinates(p);
    Barycentric<Dim> l;
    l[0] = 1.0 - xi.sum();
    l.template tail<Dim>() = xi;
    return l;
  }

  /// @brief True when every barycentric coordinate is >= -tolerance (tolerance is dimensionless:
  /// a fraction of the distance from a facet to its opposite vertex). A point on a shared facet is
  /// inside both cells; a degenerate simplex contains nothing.
  bool contains(const Point& p, double tolerance) const {
    const Barycentric<Dim> l = barycentric(p);
    // A NaN coordinate (degenerate cell) compares false, so a degenerate cell contains nothing.
    return (l.array() >= -tolerance).all();
  }

 private:
  Point origin_;
  Eigen::Matrix<double, Dim, Dim> jacobian_;
  Eigen::Matrix<double, Dim, Dim> inverse_;
  double det_ = 0;
};

/// @brief Barycentric coordinates of p in the simplex V (see AffineSimplexMap::barycentric).
template <int Dim>
Barycentric<Dim> barycentric_coordinates(const SimplexVertices<Dim>& V,
                                         const Eigen::Matrix<double, Dim, 1>& p) {
  return AffineSimplexMap<Dim>(V).barycentric(p);
}

/// @brief True when p lies in the simplex V up to a dimensionless barycentric tolerance
/// (see AffineSimplexMap::contains).
template <int Dim>
bool point_in_simplex(const SimplexVertices<Dim>& V, const Eigen::Matrix<double, Dim, 1>& p,
                      double tolerance) {
  return AffineSimplexMap<Dim>(V).contains(p, tolerance);
}

}  // namespace fsi::common
