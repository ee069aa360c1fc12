#pragma once
// Small structured meshes built in code for the parallel and I/O tests (no Gmsh needed), by
// common's box mesher (fsi/common/box_mesh.hpp, which has the node and cell order), with the tags
// these tests need.
//
//   unit_square_tri3(n)   n x n squares of [0,1]^2, each split into 2 triangles; (n+1)^2 nodes
//   unit_cube_tet4(n)     n^3 cubes of [0,1]^3, each split into 6 tetrahedra around its main
//                         diagonal (Kuhn subdivision: conforming across cubes); (n+1)^3 nodes
//   to_quadratic(mesh)    adds one mid-edge node per edge: tri3 -> tri6, tet4 -> tet10 (Gmsh order)
//
// Tags: boundary facets on x = 0 are "left" (1) and on x = 1 "right" (2); cells with centroid
// x < 1/2 are region "inner" (1), the others "outer" (2); points "origin" (node at 0) and "far"
// (node at (1,1[,1])). All cells are positively oriented. Node valence (cells per node) is computed
// by valence() directly from the cells, as the serial reference of the halo tests.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "fsi/common/box_mesh.hpp"
#include "fsi/common/mesh.hpp"

namespace fsi::test {

using common::CellType;
using common::Mesh;

namespace detail {

/// Regions from centroids, tagged boundary facets on x = 0 and x = 1, named points.
inline void add_tags(Mesh& mesh) {
  const int nv = mesh.dim + 1;
  mesh.region_tags = {{"inner", 1}, {"outer", 2}};
  mesh.boundary_tags = {{"left", 1}, {"right", 2}};
  for (std::int32_t c = 0; c < mesh.num_cells(); ++c) {
    double centroid_x = 0;
    for (int j = 0; j < nv; ++j) {
      centroid_x += mesh.node(mesh.cell(c)[j])[0] / nv;
    }
    mesh.cell_region.push_back(centroid_x < 0.5 ? 1 : 2);
    // A facet lies on x = 0 (or 1) when all its vertices do.
    for (int opposite = 0; opposite < nv; ++opposite) {
      std::vector<std::int32_t> facet;
      for (int j = 0; j < nv; ++j) {
        if (j != opposite) {
          facet.push_back(mesh.cell(c)[j]);
        }
      }
      for (const double side : {0.0, 1.0}) {
        const bool on_side = std::all_of(facet.begin(), facet.end(),
                                         [&](std::int32_t n) { return mesh.node(n)[0] == side; });
        if (on_side) {
          mesh.facets.insert(mesh.facets.end(), facet.begin(), facet.end());
          mesh.facet_tag.push_back(side == 0.0 ? 1 : 2);
        }
      }
    }
  }
  mesh.points = {{"origin", 0}, {"far", mesh.num_nodes() - 1}};
}

}  // namespace detail

inline Mesh unit_square_tri3(int n) {
  Mesh mesh = common::box_mesh({.dim = 2, .cells = {n, n, 1}});
  mesh.source = "unit_square_tri3";
  mesh.cell_region.clear();  // add_tags sets the regions
  detail::add_tags(mesh);
  return mesh;
}

inline Mesh unit_cube_tet4(int n) {
  Mesh mesh = common::box_mesh({.dim = 3, .cells = {n, n, n}});
  mesh.source = "unit_cube_tet4";
  mesh.cell_region.clear();  // add_tags sets the regions
  detail::add_tags(mesh);
  return mesh;
}

/// P2 version of a P1 mesh: one new node at the midpoint of each edge, appended after the vertices.
inline Mesh to_quadratic(const Mesh& linear) {
  Mesh mesh = linear;
  mesh.cell_type = linear.dim == 2 ? CellType::tri6 : CellType::tet10;
  mesh.cells.clear();
  mesh.facets.clear();
  std::map<std::pair<std::int32_t, std::int32_t>, std::int32_t> midpoint;
  const auto mid = [&](std::int32_t a, std::int32_t b) {
    const auto key = std::minmax(a, b);
    const auto [it, inserted] = midpoint.try_emplace(key, mesh.num_nodes());
    if (inserted) {
      for (int d = 0; d < mesh.dim; ++d) {
        mesh.x.push_back(0.5 * (linear.node(a)[d] + linear.node(b)[d]));
      }
    }
    return it->second;
  };
  // Gmsh edge order: tri6 e01 e12 e20; tet10 e01 e12 e20 e03 e23 e13; line3 e01.
  const std::vector<std::pair<int, int>> cell_edges =
      linear.dim == 2
          ? std::vector<std::pair<int, int>>{{0, 1}, {1, 2}, {2, 0}}
          : std::vector<std::pair<int, int>>{{0, 1}, {1, 2}, {2, 0}, {0, 3}, {2, 3}, {1, 3}};
  const std::vector<std::pair<int, int>> facet_edges =
      linear.dim == 2 ? std::vector<std::pair<int, int>>{{0, 1}}
                      : std::vector<std::pair<int, int>>{{0, 1}, {1, 2}, {2, 0}};
  const int nv = linear.dim + 1;
  for (std::int32_t c = 0; c < linear.num_cells(); ++c) {
    const std::int32_t* v = linear.cell(c);
    mesh.cells.insert(mesh.cells.end(), v, v + nv);
    for (const auto& [a, b] : cell_edges) {
      mesh.cells.push_back(mid(v[a], v[b]));
    }
  }
  for (std::int32_t f = 0; f < linear.num_facets(); ++f) {
    const std::int32_t* v = linear.facet(f);
    mesh.facets.insert(mesh.facets.end(), v, v + linear.dim);
    for (const auto& [a, b] : facet_edges) {
      mesh.facets.push_back(mid(v[a], v[b]));
    }
  }
  mesh.source = linear.source + "_p2";
  return mesh;
}

/// Number of cells touching each node, counted directly from the cell list.
inline std::vector<double> valence(const Mesh& mesh) {
  std::vector<double> count(static_cast<std::size_t>(mesh.num_nodes()), 0.0);
  for (const std::int32_t n : mesh.cells) {
    count[n] += 1.0;
  }
  return count;
}

}  // namespace fsi::test
