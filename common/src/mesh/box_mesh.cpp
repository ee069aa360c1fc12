// Structured box meshes (box_mesh.hpp).
#include "fsi/common/box_mesh.hpp"

#include <string>
#include <utility>

#include "fsi/common/basis.hpp"
#include "fsi/common/error.hpp"

namespace fsi::common {
namespace {

/// The node grid: points per axis and the index of grid point (i, j, k).
struct Grid {
  std::array<int, 3> points{1, 1, 1};
  std::int32_t id(const std::array<int, 3>& p) const {
    return static_cast<std::int32_t>(p[0] + points[0] * (p[1] + points[1] * p[2]));
  }
};

void add_nodes(Mesh& m, const Grid& g, const BoxMeshSpec& s) {
  for (int k = 0; k < g.points[2]; ++k) {
    for (int j = 0; j < g.points[1]; ++j) {
      for (int i = 0; i < g.points[0]; ++i) {
        const int p[3] = {i, j, k};
        // Interpolate between the corners by index so that grid points are exact for dyadic boxes.
        for (int a = 0; a < s.dim; ++a)
          m.x.push_back(s.lower[a] + (s.upper[a] - s.lower[a]) * p[a] / (g.points[a] - 1));
      }
    }
  }
}

/// One cell from its vertices (grid points), with the edge midpoints of an order-2 mesh.
template <int Dim>
void add_cell(Mesh& m, const Grid& g, const std::array<std::array<int, 3>, Dim + 1>& v, int order) {
  for (const auto& p : v) m.cells.push_back(g.id(p));
  if (order == 2) {
    for (const auto& e : P2Edges<Dim>::vertices) {
      std::array<int, 3> mid{};
      for (int a = 0; a < 3; ++a) mid[a] = (v[e[0]][a] + v[e[1]][a]) / 2;
      m.cells.push_back(g.id(mid));
    }
  }
  m.cell_region.push_back(0);
}

void add_triangles(Mesh& m, const Grid& g, const BoxMeshSpec& s) {
  const int h = s.order;
  for (int j = 0; j < s.cells[1]; ++j) {
    for (int i = 0; i < s.cells[0]; ++i) {
      const std::array<int, 3> a{h * i, h * j, 0}, b{h * i + h, h * j, 0},
          c{h * i + h, h * j + h, 0}, d{h * i, h * j + h, 0};
      if (s.diagonals == BoxDiagonals::same || (i + j) % 2 == 0) {  // diagonal a-c
        add_cell<2>(m, g, {a, b, c}, s.order);
        add_cell<2>(m, g, {a, c, d}, s.order);
      } else {  // diagonal b-d
        add_cell<2>(m, g, {a, b, d}, s.order);
        add_cell<2>(m, g, {b, c, d}, s.order);
      }
    }
  }
}

void add_tetrahedra(Mesh& m, const Grid& g, const BoxMeshSpec& s) {
  // Kuhn: one tetrahedron per ordering of the axes; the odd orderings wind negatively, so two of
  // their vertices swap.
  constexpr int orders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  constexpr bool odd[6] = {false, true, true, false, false, true};
  const int h = s.order;
  for (int k = 0; k < s.cells[2]; ++k) {
    for (int j = 0; j < s.cells[1]; ++j) {
      for (int i = 0; i < s.cells[0]; ++i) {
        for (int o = 0; o < 6; ++o) {
          std::array<std::array<int, 3>, 4> v;
          v[0] = {h * i, h * j, h * k};
          for (int step = 0; step < 3; ++step) {
            v[step + 1] = v[step];
            v[step + 1][orders[o][step]] += h;
          }
          if (odd[o])
            std::swap(v[1], v[2]);
          add_cell<3>(m, g, v, s.order);
        }
      }
    }
  }
}

/// The facets of cells whose nodes all lie on one face of the box (found by their grid indices,
/// so without a tolerance), and the named corners.
void tag_faces(Mesh& m, const Grid& g, const BoxMeshSpec& s) {
  const char* const names[] = {"left", "right", "bottom", "top", "back", "front"};
  for (int f = 0; f < 2 * s.dim; ++f) m.boundary_tags[names[f]] = f + 1;
  auto grid_index = [&](std::int32_t node, int axis) {
    const int stride = axis == 0 ? 1 : axis == 1 ? g.points[0] : g.points[0] * g.points[1];
    return (node / stride) % g.points[axis];
  };
  const int npf = nodes_per_facet(m.cell_type);
  for (std::int32_t c = 0; c < m.num_cells(); ++c) {
    const std::int32_t* nodes = m.cell(c);
    for (int lf = 0; lf < facets_per_cell(m.cell_type); ++lf) {
      const int* local = facet_local_nodes(m.cell_type, lf);
      for (int axis = 0; axis < s.dim; ++axis) {
        for (int side = 0; side < 2; ++side) {
          const int plane = side * (g.points[axis] - 1);
          bool on = true;
          for (int a = 0; a < npf; ++a) on = on && grid_index(nodes[local[a]], axis) == plane;
          if (!on)
            continue;
          for (int a = 0; a < npf; ++a) m.facets.push_back(nodes[local[a]]);
          m.facet_tag.push_back(2 * axis + side + 1);
        }
      }
    }
  }
  for (int corner = 0; corner < (1 << s.dim); ++corner) {
    std::array<int, 3> p{0, 0, 0};
    std::string name = "corner_";
    for (int axis = 0; axis < s.dim; ++axis) {
      const int bit = (corner >> axis) & 1;
      p[axis] = bit * (g.points[axis] - 1);
      name += static_cast<char>('0' + bit);
    }
    m.points[name] = g.id(p);
  }
  m.points["origin"] = 0;
}

}  // namespace

Mesh box_mesh(const BoxMeshSpec& s) {
  FSI_CHECK(s.dim == 2 || s.dim == 3, "box_mesh: dim must be 2 or 3 (got " << s.dim << ")");
  FSI_CHECK(s.order == 1 || s.order == 2, "box_mesh: order must be 1 or 2 (got " << s.order << ")");
  Grid g;
  for (int a = 0; a < s.dim; ++a) {
    FSI_CHECK(s.cells[a] > 0 && s.upper[a] > s.lower[a],
              "box_mesh: axis " << a << " needs cells > 0 and upper > lower (got " << s.cells[a]
                                << " cells on [" << s.lower[a] << ", " << s.upper[a] << "])");
    g.points[a] = s.order * s.cells[a] + 1;
  }
  Mesh m;
  m.dim = s.dim;
  m.cell_type = s.dim == 2 ? (s.order == 1 ? CellType::tri3 : CellType::tri6)
                           : (s.order == 1 ? CellType::tet4 : CellType::tet10);
  m.source = "box_mesh";
  add_nodes(m, g, s);
  if (s.dim == 2)
    add_triangles(m, g, s);
  else
    add_tetrahedra(m, g, s);
  if (s.tag_faces)
    tag_faces(m, g, s);
  return m;
}

}  // namespace fsi::common
