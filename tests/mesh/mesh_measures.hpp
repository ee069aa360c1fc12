#pragma once
// Test helpers: measures of a mesh computed through the isoparametric map, so that P2 meshes of
// curved geometry are measured with their curved cells.
#include <cmath>

#include "fsi/common/basis.hpp"
#include "fsi/common/mesh.hpp"
#include "fsi/common/quadrature.hpp"

namespace fsi::mesh_test {

template <class Basis>
double total_measure(const fsi::common::Mesh& mesh) {
  const fsi::common::BasisTabulation<Basis> tab(fsi::common::simplex_quadrature(Basis::dim, 2));
  double sum = 0;
  for (std::int32_t c = 0; c < mesh.num_cells(); ++c) {
    const auto X = fsi::common::gather_cell_coordinates<Basis>(mesh.x.data(), mesh.cell(c));
    for (int q = 0; q < tab.num_points(); ++q) {
      sum += tab.weights[q] *
             fsi::common::IsoparametricMap<Basis>::evaluate(X, tab.gradients[q]).det_jacobian;
    }
  }
  return sum;
}

/// Area (2D) or volume (3D) of the mesh.
inline double mesh_measure(const fsi::common::Mesh& mesh) {
  using namespace fsi::common;
  switch (mesh.cell_type) {
    case CellType::tri3: return total_measure<P1Triangle>(mesh);
    case CellType::tri6: return total_measure<P2Triangle>(mesh);
    case CellType::tet4: return total_measure<P1Tetrahedron>(mesh);
    case CellType::tet10: return total_measure<P2Tetrahedron>(mesh);
  }
  return 0;
}

/// Total length (2D) or area (3D) of the straight facets with the given tag, from their vertices.
inline double facet_measure(const fsi::common::Mesh& mesh, int tag) {
  double sum = 0;
  for (std::int32_t f = 0; f < mesh.num_facets(); ++f) {
    if (mesh.facet_tag[f] != tag)
      continue;
    const double* a = mesh.node(mesh.facet(f)[0]);
    const double* b = mesh.node(mesh.facet(f)[1]);
    if (mesh.dim == 2) {
      sum += std::hypot(b[0] - a[0], b[1] - a[1]);
    } else {
      const double* c = mesh.node(mesh.facet(f)[2]);
      const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
      const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      sum += 0.5 * std::sqrt(std::pow(u[1] * v[2] - u[2] * v[1], 2) +
                             std::pow(u[2] * v[0] - u[0] * v[2], 2) +
                             std::pow(u[0] * v[1] - u[1] * v[0], 2));
    }
  }
  return sum;
}

}  // namespace fsi::mesh_test
