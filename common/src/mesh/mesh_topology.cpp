// Node-to-cell adjacency and the cell of each tagged facet.
#include <algorithm>
#include <sstream>

#include "fsi/common/error.hpp"
#include "fsi/common/mesh.hpp"

namespace fsi::common {

Adjacency node_to_cells(const Mesh& mesh) {
  const int npc = nodes_per_cell(mesh.cell_type);
  const std::int32_t n = mesh.num_nodes();
  Adjacency adj;
  adj.offsets.assign(static_cast<std::size_t>(n) + 1, 0);
  for (std::int32_t node : mesh.cells) ++adj.offsets[node + 1];
  for (std::int32_t i = 0; i < n; ++i) adj.offsets[i + 1] += adj.offsets[i];
  adj.items.resize(mesh.cells.size());
  std::vector<std::int32_t> fill(adj.offsets.begin(), adj.offsets.end() - 1);
  // Cells in increasing order, so each node's list comes out sorted.
  for (std::int32_t c = 0; c < mesh.num_cells(); ++c) {
    for (int j = 0; j < npc; ++j) adj.items[fill[mesh.cell(c)[j]]++] = c;
  }
  return adj;
}

namespace {

// Local facet of cell c whose vertices are exactly the given ones, or -1.
int matching_local_facet(const Mesh& mesh, std::int32_t c, const std::int32_t* facet_vertices,
                         int num_facet_vertices) {
  const std::int32_t* cell = mesh.cell(c);
  for (int lf = 0; lf < facets_per_cell(mesh.cell_type); ++lf) {
    const int* local = facet_local_nodes(mesh.cell_type, lf);
    bool all = true;
    for (int k = 0; k < num_facet_vertices && all; ++k) {
      all = std::find(facet_vertices, facet_vertices + num_facet_vertices, cell[local[k]]) !=
            facet_vertices + num_facet_vertices;
    }
    if (all)
      return lf;
  }
  return -1;
}

}  // namespace

FacetCells facet_to_cell(const Mesh& mesh) {
  const Adjacency around = node_to_cells(mesh);
  const int nv = cell_dimension(mesh.cell_type);  // vertices of a facet
  FacetCells out;
  out.cell.resize(mesh.num_facets());
  out.local_facet.resize(mesh.num_facets());
  for (std::int32_t f = 0; f < mesh.num_facets(); ++f) {
    const std::int32_t* vertices = mesh.facet(f);  // facet vertices come first (mesh.hpp)
    int found = -1;
    // Candidates: the cells around the facet's first vertex, in increasing order, so the first
    // match is the lowest-index cell.
    for (const std::int32_t* c = around.begin(vertices[0]); c != around.end(vertices[0]); ++c) {
      found = matching_local_facet(mesh, *c, vertices, nv);
      if (found >= 0) {
        out.cell[f] = *c;
        out.local_facet[f] = found;
        break;
      }
    }
    if (found < 0) {
      std::ostringstream nodes;
      for (int k = 0; k < nodes_per_facet(mesh.cell_type); ++k) {
        nodes << (k ? " " : "") << mesh.facet(f)[k];
      }
      FSI_FAIL(mesh.source << ": tagged facet " << f << " (tag " << mesh.facet_tag[f] << ", nodes "
                           << nodes.str() << ") is not a facet of any cell");
    }
  }
  return out;
}

}  // namespace fsi::common
