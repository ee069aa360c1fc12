// Refusal of inverted and degenerate cells (mesh.hpp: check_cell_orientation).
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "fsi/common/basis.hpp"
#include "fsi/common/error.hpp"
#include "fsi/common/geometry.hpp"
#include "fsi/common/mesh.hpp"
#include "fsi/common/quadrature.hpp"

namespace fsi::common {
namespace {

// Reference points where det J is checked: every node (vertices and, for P2, edge midpoints) and,
// for P2, the points of a degree-4 rule. For P1, J is constant and one point suffices.
template <class Basis>
std::vector<typename Basis::ReferenceGradients> check_point_gradients() {
  std::vector<typename Basis::ReferenceGradients> grads;
  if constexpr (Basis::degree == 1) {
    grads.push_back(Basis::reference_gradients(Basis::node(0)));
  } else {
    for (int a = 0; a < Basis::num_nodes; ++a) {
      grads.push_back(Basis::reference_gradients(Basis::node(a)));
    }
    const QuadratureRule& rule = simplex_quadrature(Basis::dim, 4);
    for (int q = 0; q < rule.num_points(); ++q) {
      grads.push_back(
          Basis::reference_gradients(Eigen::Map<const typename Basis::Point>(rule.point(q))));
    }
  }
  return grads;
}

template <class Basis>
void check_cells(const Mesh& mesh, double relative_tolerance) {
  const auto grads = check_point_gradients<Basis>();
  for (std::int32_t c = 0; c < mesh.num_cells(); ++c) {
    const auto X = gather_cell_coordinates<Basis>(mesh.x.data(), mesh.cell(c));
    const SimplexVertices<Basis::dim> V = X.template leftCols<Basis::dim + 1>();
    const double h = simplex_diameter<Basis::dim>(V);
    const double threshold = relative_tolerance * std::pow(h, Basis::dim);
    double worst = std::numeric_limits<double>::infinity();
    for (const auto& dN : grads) {
      worst = std::min(worst, (X * dN).determinant());
    }
    if (!(worst > threshold)) {  // also catches NaN coordinates
      std::ostringstream centroid;
      const auto mid = simplex_centroid<Basis::dim>(V);
      for (int k = 0; k < Basis::dim; ++k) centroid << (k ? ", " : "") << mid[k];
      FSI_FAIL((mesh.source.empty() ? std::string("mesh") : mesh.source)
               << ": cell " << c << " (" << cell_type_name(mesh.cell_type) << ", centroid ("
               << centroid.str() << ")) is " << (worst < 0 ? "inverted" : "degenerate")
               << ": det J = " << worst << " (expected > " << threshold << " = "
               << relative_tolerance << " * h^" << Basis::dim << ", h = " << h << ")");
    }
  }
}

}  // namespace

void check_cell_orientation(const Mesh& mesh, double relative_tolerance) {
  switch (mesh.cell_type) {
    case CellType::tri3: check_cells<P1Triangle>(mesh, relative_tolerance); break;
    case CellType::tri6: check_cells<P2Triangle>(mesh, relative_tolerance); break;
    case CellType::tet4: check_cells<P1Tetrahedron>(mesh, relative_tolerance); break;
    case CellType::tet10: check_cells<P2Tetrahedron>(mesh, relative_tolerance); break;
  }
}

}  // namespace fsi::common
