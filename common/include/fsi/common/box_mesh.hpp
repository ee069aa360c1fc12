#pragma once
// Structured simplicial meshes of an axis-aligned box, built in memory (no Gmsh): for the tests,
// the fake programs and the coupling benchmark, fast and exactly known.
//
// Nodes: a grid of order * cells[k] + 1 points along axis k (order 1: the cells' vertices; order
// 2: also their edge midpoints), numbered i + N0 (j + N1 k), at lower + (upper - lower) i / (N0 -
// 1). Cells: each grid square cut into 2 triangles, (a, b, c) and (a, c, d) with a the lowest
// corner and c the opposite one (BoxDiagonals::same), or alternately along b-d where i + j is odd
// (alternating: no preferred direction); each cube cut into the 6 Kuhn tetrahedra, one per
// ordering of the axes, walking from the lowest corner to the highest one axis at a time (they
// conform across cubes). Every cell is positively oriented; order 2 adds the edge midpoints in
// mesh.hpp's node order (tri6, tet10).
// Tags (tag_faces): the boundary facets on each face, left (x = lower) 1, right 2, bottom (y) 3,
// top 4, back (z) 5, front 6; points "origin" (node 0) and "corner_<i><j>[<k>]" (0/1 per axis,
// e.g. corner_10 at (upper x, lower y)).
#include <array>

#include "fsi/common/mesh.hpp"

namespace fsi::common {

/// @brief How 2D grid squares are cut (see the file comment).
enum class BoxDiagonals { same, alternating };

/// @brief What box_mesh() builds.
struct BoxMeshSpec {
  int dim = 2;                           ///< 2 (triangles) or 3 (tetrahedra)
  std::array<int, 3> cells{1, 1, 1};     ///< cells along each axis (the third unused in 2D)
  std::array<double, 3> lower{0, 0, 0};  ///< the box's lowest corner
  std::array<double, 3> upper{1, 1, 1};  ///< its highest corner
  int order = 1;                         ///< 1: tri3/tet4, 2: tri6/tet10
  BoxDiagonals diagonals = BoxDiagonals::same;
  bool tag_faces = false;  ///< tagged boundary facets and named corners
};

/// @brief The mesh of the file comment. Throws fsi::common::Error for a dim other than 2 or 3, an
/// order other than 1 or 2, a cell count below 1 or an empty box.
Mesh box_mesh(const BoxMeshSpec& spec);

}  // namespace fsi::common
