#pragma once
// Structured quadratic meshes of boxes for the solid tests (no Gmsh, so the tests are fast and
// exactly reproducible), by common's box mesher (fsi/common/box_mesh.hpp, which has the node and
// cell order): [0,Lx]x[0,Ly] in tri6 (each grid square cut along its diagonal), and
// [0,Lx]x[0,Ly]x[0,Lz] in tet10 (each grid cube cut into the 6 Kuhn tetrahedra, which conform
// across cubes). Boundary tags: left (x=0), right (x=Lx), bottom (y=0), top (y=Ly) and, in 3D,
// back (z=0), front (z=Lz). Named points: "origin" and every corner as "corner_<i><j>[<k>]" with
// 0/1 per axis (e.g. corner_10 is (Lx, 0)).
#include <array>
#include <cstdint>
#include <random>

#include "fsi/common/mesh.hpp"

namespace fsi::solid::testing {

/// tri6 mesh of [0,lx]x[0,ly] with nx x ny grid squares.
fsi::common::Mesh box_tri6(int nx, int ny, double lx, double ly);
/// tet10 mesh of [0,lx]x[0,ly]x[0,lz] with nx x ny x nz grid cubes.
fsi::common::Mesh box_tet10(int nx, int ny, int nz, double lx, double ly, double lz);
/// tri3 / tet4 meshes of the same boxes (for the "P1 mesh given to the solid" test).
fsi::common::Mesh box_tri3(int nx, int ny, double lx, double ly);

/// Move every node not on the boundary by up to `fraction` of the smallest grid spacing in each
/// direction (deterministic seed), keeping every cell positively oriented for fraction <= 0.15.
void perturb_interior(fsi::common::Mesh& mesh, double fraction, unsigned seed = 7);

}  // namespace fsi::solid::testing
