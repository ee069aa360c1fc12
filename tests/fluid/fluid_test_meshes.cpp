// Structured test meshes (see fluid_test_meshes.hpp).
#include "fluid_test_meshes.hpp"

#include <array>
#include <utility>

namespace fsi::fluid::testing {

common::Mesh rectangle_mesh(int nx, int ny, double lx, double ly, bool alternate_diagonals) {
  common::Mesh m;
  m.dim = 2;
  m.cell_type = common::CellType::tri3;
  m.source = "rectangle_mesh(" + std::to_string(nx) + "x" + std::to_string(ny) + ")";
  auto id = [&](int i, int j) { return static_cast<std::int32_t>(j * (nx + 1) + i); };
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      m.x.push_back(lx * i / nx);
      m.x.push_back(ly * j / ny);
    }
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const std::int32_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (!alternate_diagonals || (i + j) % 2 == 0) {  // diagonal a-c
        m.cells.insert(m.cells.end(), {a, b, c, a, c, d});
      } else {  // diagonal b-d
        m.cells.insert(m.cells.end(), {a, b, d, b, c, d});
      }
      m.cell_region.insert(m.cell_region.end(), {0, 0});
    }
  }
  m.boundary_tags = {{"left", 1}, {"right", 2}, {"bottom", 3}, {"top", 4}};
  for (int j = 0; j < ny; ++j) {
    m.facets.insert(m.facets.end(), {id(0, j), id(0, j + 1)});
    m.facet_tag.push_back(1);
    m.facets.insert(m.facets.end(), {id(nx, j), id(nx, j + 1)});
    m.facet_tag.push_back(2);
  }
  for (int i = 0; i < nx; ++i) {
    m.facets.insert(m.facets.end(), {id(i, 0), id(i + 1, 0)});
    m.facet_tag.push_back(3);
    m.facets.insert(m.facets.end(), {id(i, ny), id(i + 1, ny)});
    m.facet_tag.push_back(4);
  }
  return m;
}

common::Mesh box_mesh(int nx, int ny, int nz, double lx, double ly, double lz) {
  common::Mesh m;
  m.dim = 3;
  m.cell_type = common::CellType::tet4;
  m.source =
      "box_mesh(" + std::to_string(nx) + "x" + std::to_string(ny) + "x" + std::to_string(nz) + ")";
  auto id = [&](int i, int j, int k) {
    return static_cast<std::int32_t>((k * (ny + 1) + j) * (nx + 1) + i);
  };
  for (int k = 0; k <= nz; ++k) {
    for (int j = 0; j <= ny; ++j) {
      for (int i = 0; i <= nx; ++i) {
        m.x.insert(m.x.end(), {lx * i / nx, ly * j / ny, lz * k / nz});
      }
    }
  }
  // Kuhn subdivision: six tetrahedra along the main diagonal v0 -> v7, following the paths
  // that increase one coordinate at a time.
  static constexpr std::array<std::array<int, 3>, 6> orders{
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        for (const auto& order : orders) {
          int p[3] = {i, j, k};
          std::array<std::int32_t, 4> tet;
          tet[0] = id(p[0], p[1], p[2]);
          for (int s = 0; s < 3; ++s) {
            ++p[order[s]];
            tet[s + 1] = id(p[0], p[1], p[2]);
          }
          // Odd permutations give negatively oriented tetrahedra: swap two vertices.
          const bool odd = (order[0] == 0 && order[1] == 2) || (order[0] == 1 && order[1] == 0) ||
                           (order[0] == 2 && order[1] == 1);
          if (odd)
            std::swap(tet[1], tet[2]);
          m.cells.insert(m.cells.end(), tet.begin(), tet.end());
          m.cell_region.push_back(0);
        }
      }
    }
  }
  m.boundary_tags = {{"left", 1}, {"right", 2}, {"bottom", 3},
                     {"top", 4},  {"front", 5}, {"back", 6}};
  // Each boundary square is split along the diagonal that the Kuhn tetrahedra use (from the
  // corner with the lowest indices to the highest), so the facets are facets of cells.
  auto square = [&](std::int32_t a, std::int32_t b, std::int32_t c, std::int32_t d, int tag) {
    // a: lowest corner, c: opposite corner, b and d the others.
    m.facets.insert(m.facets.end(), {a, b, c, a, c, d});
    m.facet_tag.insert(m.facet_tag.end(), {tag, tag});
  };
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < ny; ++j) {
      square(id(0, j, k), id(0, j + 1, k), id(0, j + 1, k + 1), id(0, j, k + 1), 1);
      square(id(nx, j, k), id(nx, j + 1, k), id(nx, j + 1, k + 1), id(nx, j, k + 1), 2);
    }
  }
  for (int k = 0; k < nz; ++k) {
    for (int i = 0; i < nx; ++i) {
      square(id(i, 0, k), id(i + 1, 0, k), id(i + 1, 0, k + 1), id(i, 0, k + 1), 3);
      square(id(i, ny, k), id(i + 1, ny, k), id(i + 1, ny, k + 1), id(i, ny, k + 1), 4);
    }
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      square(id(i, j, 0), id(i + 1, j, 0), id(i + 1, j + 1, 0), id(i, j + 1, 0), 5);
      square(id(i, j, nz), id(i + 1, j, nz), id(i + 1, j + 1, nz), id(i, j + 1, nz), 6);
    }
  }
  return m;
}

}  // namespace fsi::fluid::testing
