#pragma once
// Quadrature rules on the reference simplices.
//
// Reference triangle:    (0,0), (1,0), (0,1)              area   1/2
// Reference tetrahedron: (0,0,0), (1,0,0), (0,1,0), (0,0,1) volume 1/6
//
// Points are given in reference coordinates xi (dim per point); the weights sum to the reference
// volume, so that  int_K f dx  ~=  sum_q w_q f(x(xi_q)) |det J(xi_q)|.
// Only rules with all weights positive and all points strictly inside the simplex are tabulated
// (negative weights, as in the 4-point degree-3 triangle rule or the 5- and 11-point Keast rules,
// make lumped or consistent mass matrices indefinite). A degree without its own positive rule is
// served by the next higher one (simplex_quadrature() picks the cheapest rule of at least p).
//
// Tabulated (degree: points), each value refined to full double precision from the symmetric
// moment equations (see the source file for the orbits and the published origins):
//   triangle:    1:1  2:3  4:6  5:7  6:12   (Strang & Fix 1973; Dunavant 1985)
//   tetrahedron: 1:1  2:4  3:8  5:14        (Keast 1986; Walkington 2000)
#include <vector>

namespace fsi::common {

/// @brief A quadrature rule on a reference simplex; see the file comment for the conventions.
struct QuadratureRule {
  int dim = 0;                  ///< 2 (triangle) or 3 (tetrahedron)
  int degree = 0;               ///< exact for every polynomial of total degree <= degree
  std::vector<double> points;   ///< reference coordinates xi, dim per point
  std::vector<double> weights;  ///< one per point, summing to reference_simplex_volume(dim)
  const char* source = "";      ///< where the rule is published

  int num_points() const { return static_cast<int>(weights.size()); }
  const double* point(int q) const { return points.data() + static_cast<std::size_t>(q) * dim; }
};

/// @brief Volume of the reference simplex: 1/2 in 2D, 1/6 in 3D.
double reference_simplex_volume(int dim);

/// @brief Every rule tabulated for the reference simplex of dimension dim (2 or 3), in increasing
/// degree (and, for equal degree, increasing cost).
const std::vector<QuadratureRule>& simplex_quadrature_rules(int dim);

/// @brief The cheapest tabulated rule exact to at least `min_degree` (>= 0; degree 0 gives the
/// 1-point rule). Throws fsi::common::Error naming the highest degree available when min_degree is
/// above it, or when dim is not 2 or 3. The reference stays valid for the life of the program.
const QuadratureRule& simplex_quadrature(int dim, int min_degree);

/// @brief Highest degree tabulated for dim (6 in 2D, 5 in 3D).
int max_simplex_quadrature_degree(int dim);

}  // namespace fsi::common
