#include "fsi/common/partition.hpp"

#include <metis.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <sstream>
#include <string>
#include <utility>

#include "fsi/common/error.hpp"

namespace fsi::common {
namespace {

/// A facet identified by its sorted corner vertices (the third is -1 for a triangle's edge).
using FacetKey = std::array<std::int32_t, 3>;

struct FacetOfCell {
  FacetKey key;
  std::int32_t cell;
  bool operator<(const FacetOfCell& other) const {
    return key != other.key ? key < other.key : cell < other.cell;
  }
};

/// Sort the first count (2 or 3) entries ascending. Written out because GCC 12 reports false
/// -Warray-bounds warnings for std::sort on a std::array prefix.
void sort_vertices(FacetKey& key, int count) {
  for (int i = 1; i < count; ++i) {
    for (int j = i; j > 0 && key[j - 1] > key[j]; --j) {
      std::swap(key[j - 1], key[j]);
    }
  }
}

/// Every facet of every cell (the facet opposite vertex i, for each corner vertex i), sorted so
/// that the copies of one facet are adjacent.
std::vector<FacetOfCell> sorted_cell_facets(const Mesh& mesh) {
  const int nv = vertices_per_cell(mesh.cell_type);
  std::vector<FacetOfCell> facets;
  facets.reserve(static_cast<std::size_t>(mesh.num_cells()) * nv);
  for (std::int32_t c = 0; c < mesh.num_cells(); ++c) {
    const std::int32_t* nodes = mesh.cell(c);
    for (int opposite = 0; opposite < nv; ++opposite) {
      FacetKey key{-1, -1, -1};
      int k = 0;
      for (int v = 0; v < nv; ++v) {
        if (v != opposite) {
          key[k++] = nodes[v];
        }
      }
      sort_vertices(key, k);
      facets.push_back({key, c});
    }
  }
  std::sort(facets.begin(), facets.end());
  return facets;
}

std::string facet_text(const FacetKey& key) {
  std::ostringstream os;  // not string operator+: GCC 12 gives a false -Wrestrict warning on it
  os << key[0] << " " << key[1];
  if (key[2] >= 0) {
    os << " " << key[2];
  }
  return os.str();
}

}  // namespace

Adjacency dual_graph(const Mesh& mesh) {
  const std::vector<FacetOfCell> facets = sorted_cell_facets(mesh);
  std::vector<std::pair<std::int32_t, std::int32_t>> edges;  // both directions
  for (std::size_t i = 0; i < facets.size();) {
    std::size_t j = i + 1;
    while (j < facets.size() && facets[j].key == facets[i].key) {
      ++j;
    }
    FSI_CHECK(j - i <= 2, mesh.source << ": the facet with vertices " << facet_text(facets[i].key)
                                      << " is shared by " << (j - i)
                                      << " cells (expected at most 2: the mesh is not manifold)");
    if (j - i == 2) {
      edges.emplace_back(facets[i].cell, facets[i + 1].cell);
      edges.emplace_back(facets[i + 1].cell, facets[i].cell);
    }
    i = j;
  }
  std::sort(edges.begin(), edges.end());

  Adjacency graph;
  graph.offsets.assign(static_cast<std::size_t>(mesh.num_cells()) + 1, 0);
  graph.items.reserve(edges.size());
  for (const auto& [from, to] : edges) {
    ++graph.offsets[from + 1];
    graph.items.push_back(to);
  }
  for (std::int32_t c = 0; c < mesh.num_cells(); ++c) {
    graph.offsets[c + 1] += graph.offsets[c];
  }
  return graph;
}

std::vector<int> partition_cells(const Mesh& mesh, int num_parts) {
  FSI_CHECK(num_parts >= 1,
            "partition_cells: number of parts must be >= 1 (got " << num_parts << ")");
  const std::int32_t num_cells = mesh.num_cells();
  if (num_parts == 1 || num_cells == 0) {
    return std::vector<int>(static_cast<std::size_t>(num_cells), 0);
  }
  const Adjacency graph = dual_graph(mesh);

  // METIS takes idx_t arrays; convert here and nowhere else.
  std::vector<idx_t> xadj(graph.offsets.begin(), graph.offsets.end());
  std::vector<idx_t> adjncy(graph.items.begin(), graph.items.end());
  idx_t num_vertices = num_cells;
  idx_t num_constraints = 1;
  idx_t parts = num_parts;
  idx_t edge_cut = 0;
  std::vector<idx_t> part(static_cast<std::size_t>(num_cells), 0);
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_NUMBERING] = 0;
  options[METIS_OPTION_SEED] = 1;  // fixed: the partition depends on the mesh and num_parts only
  // A graph without edges (one cell, or cells touching only at vertices) is still valid input;
  // METIS needs a non-null adjacency pointer, hence the dummy entry.
  if (adjncy.empty()) {
    adjncy.push_back(0);
  }
  const int status = METIS_PartGraphKway(&num_vertices, &num_constraints, xadj.data(),
                                         adjncy.data(), nullptr, nullptr, nullptr, &parts, nullptr,
                                         nullptr, options, &edge_cut, part.data());
  FSI_CHECK(status == METIS_OK, mesh.source << ": METIS_PartGraphKway failed (status " << status
                                            << ") partitioning " << num_cells << " cells into "
                                            << num_parts << " parts");
  return std::vector<int>(part.begin(), part.end());
}

}  // namespace fsi::common
