#pragma once
// Structured simplex meshes for the fluid tests, built in memory by common's box mesher
// (fsi/common/box_mesh.hpp, which has the node and cell order): fast and exactly known.
//
// rectangle_mesh: [0, lx] x [0, ly], nx x ny squares each cut into two triangles along alternating
// diagonals (no preferred direction), boundary tags left (x = 0), right, bottom (y = 0), top.
// box_mesh: [0, lx] x [0, ly] x [0, lz], each cube cut into six tetrahedra (Kuhn), tags left,
// right, bottom, top, back (z = 0), front.
#include <cstdint>
#include <string>

#include "fsi/common/mesh.hpp"

namespace fsi::fluid::testing {

/// alternate_diagonals = false: every square cut along the same diagonal (a mesh whose P1 operators
/// map functions of y alone to functions of y alone: used where the tests need that).
common::Mesh rectangle_mesh(int nx, int ny, double lx = 1.0, double ly = 1.0,
                            bool alternate_diagonals = true);
common::Mesh box_mesh(int nx, int ny, int nz, double lx = 1.0, double ly = 1.0, double lz = 1.0);

}  // namespace fsi::fluid::testing
