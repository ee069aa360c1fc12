// Structured box meshes (box_mesh.hpp).
#include "box_mesh.hpp"

#include <utility>

#include "fsi/common/error.hpp"

namespace fsi::coupler::tools {
namespace {

double signed_volume(const common::Mesh& m, const std::int32_t* v) {
  const double* a = m.node(v[0]);
  double e[3][3] = {};
  for (int i = 1; i <= m.dim; ++i) {
    for (int k = 0; k < m.dim; ++k) e[i - 1][k] = m.node(v[i])[k] - a[k];
  }
  if (m.dim == 2)
    return e[0][0] * e[1][1] - e[0][1] * e[1][0];
  return e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
         e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
         e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
}

}  // namespace

common::Mesh box_mesh(int dim, std::array<int, 3> cells, std::array<double, 3> lower,
                      std::array<double, 3> upper) {
  FSI_CHECK(dim == 2 || dim == 3, "box_mesh: dim must be 2 or 3 (got " << dim << ")");
  common::Mesh m;
  m.dim = dim;
  m.cell_type = dim == 2 ? common::CellType::tri3 : common::CellType::tet4;
  m.source = "box_mesh";
  const int nx = cells[0], ny = cells[1], nz = dim == 3 ? cells[2] : 0;
  FSI_CHECK(nx > 0 && ny > 0 && (dim == 2 || nz > 0), "box_mesh: cell counts must be > 0");
  auto node = [&](int i, int j, int k) {
    return static_cast<std::int32_t>(i + (nx + 1) * (j + (ny + 1) * k));
  };
  for (int k = 0; k <= nz; ++k) {
    for (int j = 0; j <= ny; ++j) {
      for (int i = 0; i <= nx; ++i) {
        // Interpolate between the corners by index so that grid points are exact for dyadic boxes.
        m.x.push_back(lower[0] + (upper[0] - lower[0]) * i / nx);
        m.x.push_back(lower[1] + (upper[1] - lower[1]) * j / ny);
        if (dim == 3)
          m.x.push_back(lower[2] + (upper[2] - lower[2]) * k / nz);
      }
    }
  }
  auto add_cell = [&](std::initializer_list<std::int32_t> v) {
    const std::size_t first = m.cells.size();
    m.cells.insert(m.cells.end(), v);
    if (signed_volume(m, m.cells.data() + first) < 0)
      std::swap(m.cells[first], m.cells[first + 1]);
    m.cell_region.push_back(0);
  };
  if (dim == 2) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        add_cell({node(i, j, 0), node(i + 1, j, 0), node(i + 1, j + 1, 0)});
        add_cell({node(i, j, 0), node(i + 1, j + 1, 0), node(i, j + 1, 0)});
      }
    }
    return m;
  }
  // Kuhn: the 6 monotone lattice paths from corner (0,0,0) to (1,1,1) of each cube.
  constexpr int paths[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        for (const auto& path : paths) {
          int c[3] = {i, j, k};
          std::int32_t v[4];
          v[0] = node(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[path[s]];
            v[s + 1] = node(c[0], c[1], c[2]);
          }
          add_cell({v[0], v[1], v[2], v[3]});
        }
      }
    }
  }
  return m;
}

}  // namespace fsi::coupler::tools
