// Structured test meshes (see fluid_test_meshes.hpp), from common's box mesher.
#include "fluid_test_meshes.hpp"

#include <string>

#include "fsi/common/box_mesh.hpp"

namespace fsi::fluid::testing {

common::Mesh rectangle_mesh(int nx, int ny, double lx, double ly, bool alternate_diagonals) {
  common::Mesh m =
      common::box_mesh({.dim = 2,
                        .cells = {nx, ny, 1},
                        .upper = {lx, ly, 1.0},
                        .diagonals = alternate_diagonals ? common::BoxDiagonals::alternating
                                                         : common::BoxDiagonals::same,
                        .tag_faces = true});
  m.source = "rectangle_mesh(" + std::to_string(nx) + "x" + std::to_string(ny) + ")";
  return m;
}

common::Mesh box_mesh(int nx, int ny, int nz, double lx, double ly, double lz) {
  common::Mesh m =
      common::box_mesh({.dim = 3, .cells = {nx, ny, nz}, .upper = {lx, ly, lz}, .tag_faces = true});
  m.source =
      "box_mesh(" + std::to_string(nx) + "x" + std::to_string(ny) + "x" + std::to_string(nz) + ")";
  return m;
}

}  // namespace fsi::fluid::testing
