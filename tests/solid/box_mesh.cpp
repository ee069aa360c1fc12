#include "box_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "fsi/common/basis.hpp"

namespace fsi::solid::testing {
namespace {

using fsi::common::CellType;
using fsi::common::Mesh;

/// Grid of (2n+1) points per axis: P2 nodes of the structured cells sit on it.
struct Grid {
  std::array<int, 3> n{1, 1, 1};  ///< points per axis
  std::array<double, 3> h{0, 0, 0};
  int dim = 2;
  int id(int i, int j, int k = 0) const { return (k * n[1] + j) * n[0] + i; }
};

void add_grid_nodes(Mesh& m, const Grid& g) {
  for (int k = 0; k < (g.dim == 3 ? g.n[2] : 1); ++k) {
    for (int j = 0; j < g.n[1]; ++j) {
      for (int i = 0; i < g.n[0]; ++i) {
        m.x.push_back(i * g.h[0]);
        m.x.push_back(j * g.h[1]);
        if (g.dim == 3) {
          m.x.push_back(k * g.h[2]);
        }
      }
    }
  }
}

/// Tag the facets of cells whose vertices all lie on one box face, and name the corners.
void tag_boundary(Mesh& m, const Grid& g) {
  const std::vector<std::string> names = {"left", "right", "bottom", "top", "back", "front"};
  for (int f = 0; f < 2 * g.dim; ++f) {
    m.boundary_tags[names[f]] = f + 1;
  }
  const int npc = fsi::common::nodes_per_cell(m.cell_type);
  const int npf = fsi::common::nodes_per_facet(m.cell_type);
  std::array<double, 3> length{};
  for (int k = 0; k < g.dim; ++k) {
    length[k] = (g.n[k] - 1) * g.h[k];
  }
  for (std::int32_t c = 0; c < m.num_cells(); ++c) {
    const std::int32_t* nodes = m.cell(c);
    for (int lf = 0; lf < fsi::common::facets_per_cell(m.cell_type); ++lf) {
      const int* local = fsi::common::facet_local_nodes(m.cell_type, lf);
      for (int axis = 0; axis < g.dim; ++axis) {
        for (int side = 0; side < 2; ++side) {
          const double plane = side * length[axis];
          bool on = true;
          for (int a = 0; a < npf; ++a) {
            on = on && std::abs(m.x[g.dim * nodes[local[a]] + axis] - plane) < 1e-12;
          }
          if (on) {
            for (int a = 0; a < npf; ++a) {
              m.facets.push_back(nodes[local[a]]);
            }
            m.facet_tag.push_back(2 * axis + side + 1);
          }
        }
      }
    }
    (void)npc;
  }
  for (int corner = 0; corner < (1 << g.dim); ++corner) {
    std::array<int, 3> ijk{0, 0, 0};
    std::string name = "corner_";
    for (int axis = 0; axis < g.dim; ++axis) {
      const int bit = (corner >> axis) & 1;
      ijk[axis] = bit * (g.n[axis] - 1);
      name += static_cast<char>('0' + bit);
    }
    m.points[name] = g.id(ijk[0], ijk[1], ijk[2]);
  }
  m.points["origin"] = 0;
}

}  // namespace

Mesh box_tri6(int nx, int ny, double lx, double ly) {
  Mesh m;
  m.dim = 2;
  m.cell_type = CellType::tri6;
  m.source = "box_tri6";
  Grid g;
  g.dim = 2;
  g.n = {2 * nx + 1, 2 * ny + 1, 1};
  g.h = {lx / (2 * nx), ly / (2 * ny), 0};
  add_grid_nodes(m, g);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const int I = 2 * i, J = 2 * j;
      // (I,J) (I+2,J) (I+2,J+2) and (I,J) (I+2,J+2) (I,J+2), both counter-clockwise.
      const std::array<std::array<int, 2>, 3> t1{{{I, J}, {I + 2, J}, {I + 2, J + 2}}};
      const std::array<std::array<int, 2>, 3> t2{{{I, J}, {I + 2, J + 2}, {I, J + 2}}};
      for (const auto& t : {t1, t2}) {
        for (int v = 0; v < 3; ++v) {
          m.cells.push_back(g.id(t[v][0], t[v][1]));
        }
        for (const auto& e : fsi::common::P2Edges<2>::vertices) {
          m.cells.push_back(g.id((t[e[0]][0] + t[e[1]][0]) / 2, (t[e[0]][1] + t[e[1]][1]) / 2));
        }
        m.cell_region.push_back(0);
      }
    }
  }
  tag_boundary(m, g);
  return m;
}

Mesh box_tri3(int nx, int ny, double lx, double ly) {
  Mesh p2 = box_tri6(nx, ny, lx, ly);
  Mesh m;
  m.dim = 2;
  m.cell_type = CellType::tri3;
  m.source = "box_tri3";
  // Keep only the vertex grid (even indices), renumbered.
  const int nxp = 2 * nx + 1;
  std::map<std::int32_t, std::int32_t> renumber;
  for (std::int32_t c = 0; c < p2.num_cells(); ++c) {
    for (int v = 0; v < 3; ++v) {
      const std::int32_t old = p2.cell(c)[v];
      auto [it, inserted] = renumber.emplace(old, static_cast<std::int32_t>(renumber.size()));
      (void)inserted;
      m.cells.push_back(it->second);
    }
    m.cell_region.push_back(0);
  }
  m.x.resize(2 * renumber.size());
  for (const auto& [old, now] : renumber) {
    m.x[2 * now] = p2.x[2 * old];
    m.x[2 * now + 1] = p2.x[2 * old + 1];
  }
  for (std::int32_t f = 0; f < p2.num_facets(); ++f) {
    m.facets.push_back(renumber.at(p2.facet(f)[0]));
    m.facets.push_back(renumber.at(p2.facet(f)[1]));
    m.facet_tag.push_back(p2.facet_tag[f]);
  }
  m.boundary_tags = p2.boundary_tags;
  (void)nxp;
  return m;
}

Mesh box_tet10(int nx, int ny, int nz, double lx, double ly, double lz) {
  Mesh m;
  m.dim = 3;
  m.cell_type = CellType::tet10;
  m.source = "box_tet10";
  Grid g;
  g.dim = 3;
  g.n = {2 * nx + 1, 2 * ny + 1, 2 * nz + 1};
  g.h = {lx / (2 * nx), ly / (2 * ny), lz / (2 * nz)};
  add_grid_nodes(m, g);
  // Kuhn subdivision: one tetrahedron per permutation of the axes, from corner 0 to corner 1.
  const std::array<std::array<int, 3>, 6> perms{
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        for (const auto& p : perms) {
          std::array<std::array<int, 3>, 4> v;
          v[0] = {2 * i, 2 * j, 2 * k};
          for (int s = 0; s < 3; ++s) {
            v[s + 1] = v[s];
            v[s + 1][p[s]] += 2;
          }
          // Orientation: det of (v1-v0, v2-v0, v3-v0) > 0, else swap v1 and v2.
          Eigen::Matrix3d J;
          for (int s = 0; s < 3; ++s) {
            for (int a = 0; a < 3; ++a) {
              J(a, s) = v[s + 1][a] - v[0][a];
            }
          }
          if (J.determinant() < 0) {
            std::swap(v[1], v[2]);
          }
          for (int s = 0; s < 4; ++s) {
            m.cells.push_back(g.id(v[s][0], v[s][1], v[s][2]));
          }
          for (const auto& e : fsi::common::P2Edges<3>::vertices) {
            m.cells.push_back(g.id((v[e[0]][0] + v[e[1]][0]) / 2, (v[e[0]][1] + v[e[1]][1]) / 2,
                                   (v[e[0]][2] + v[e[1]][2]) / 2));
          }
          m.cell_region.push_back(0);
        }
      }
    }
  }
  tag_boundary(m, g);
  return m;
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
