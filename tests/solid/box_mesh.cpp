// The solid tests' box meshes (box_mesh.hpp), from common's box mesher.
#include "box_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "fsi/common/box_mesh.hpp"

namespace fsi::solid::testing {

using fsi::common::Mesh;

namespace {

Mesh tagged_box(int dim, std::array<int, 3> cells, std::array<double, 3> upper, int order,
                const char* source) {
  Mesh m = fsi::common::box_mesh(
      {.dim = dim, .cells = cells, .upper = upper, .order = order, .tag_faces = true});
  m.source = source;
  return m;
}

}  // namespace

Mesh box_tri6(int nx, int ny, double lx, double ly) {
  return tagged_box(2, {nx, ny, 1}, {lx, ly, 1.0}, 2, "box_tri6");
}

Mesh box_tri3(int nx, int ny, double lx, double ly) {
  return tagged_box(2, {nx, ny, 1}, {lx, ly, 1.0}, 1, "box_tri3");
}

Mesh box_tet10(int nx, int ny, int nz, double lx, double ly, double lz) {
  return tagged_box(3, {nx, ny, nz}, {lx, ly, lz}, 2, "box_tet10");
}

void perturb_interior(Mesh& mesh, double fraction, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int dim = mesh.dim;
  std::array<double, 3> lo{}, hi{};
  for (int k = 0; k < dim; ++k) {
    lo[k] = hi[k] = mesh.x[k];
    for (std::int32_t n = 0; n < mesh.num_nodes(); ++n) {
      lo[k] = std::min(lo[k], mesh.x[dim * n + k]);
      hi[k] = std::max(hi[k], mesh.x[dim * n + k]);
    }
  }
  // Smallest distance between two distinct grid coordinates along each axis.
  double spacing = 1e300;
  for (int k = 0; k < dim; ++k) {
    std::vector<double> c;
    for (std::int32_t n = 0; n < mesh.num_nodes(); ++n) c.push_back(mesh.x[dim * n + k]);
    std::sort(c.begin(), c.end());
    for (std::size_t i = 1; i < c.size(); ++i) {
      if (c[i] - c[i - 1] > 1e-12)
        spacing = std::min(spacing, c[i] - c[i - 1]);
    }
  }
  for (std::int32_t n = 0; n < mesh.num_nodes(); ++n) {
    bool boundary = false;
    for (int k = 0; k < dim; ++k) {
      const double x = mesh.x[dim * n + k];
      boundary = boundary || std::abs(x - lo[k]) < 1e-12 || std::abs(x - hi[k]) < 1e-12;
    }
    for (int k = 0; k < dim; ++k) {
      const double shift = fraction * spacing * u(rng);
      if (!boundary) {
        mesh.x[dim * n + k] += shift;
      }
    }
  }
}

}  // namespace fsi::solid::testing
