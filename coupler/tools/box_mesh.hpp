#pragma once
// Structured simplicial meshes of an axis-aligned box, for coupling tests, fake programs and the
// coupling benchmark (no Gmsh needed): n[k] cells per direction, each square split into 2
// triangles, each cube into 6 tetrahedra along its main diagonal (Kuhn), which is conforming
// between neighbouring cubes. Cells are positively oriented.
#include <array>

#include "fsi/common/mesh.hpp"

namespace fsi::coupler::tools {

/// @brief tri3 (dim 2) or tet4 (dim 3) mesh of [lower, upper] with cells[k] cells along axis k.
common::Mesh box_mesh(int dim, std::array<int, 3> cells, std::array<double, 3> lower,
                      std::array<double, 3> upper);

}  // namespace fsi::coupler::tools
