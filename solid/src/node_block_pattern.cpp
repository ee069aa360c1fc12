#include "node_block_pattern.hpp"

#include <algorithm>

#include "fsi/common/error.hpp"

namespace fsi::solid::detail {

NodeBlockPattern::NodeBlockPattern(const fsi::common::Mesh& mesh)
    : dim(mesh.dim), nodes_per_cell(fsi::common::nodes_per_cell(mesh.cell_type)) {
  const std::int32_t num_nodes = mesh.num_nodes();
  const std::int32_t num_cells = mesh.num_cells();
  const fsi::common::Adjacency cells_of = fsi::common::node_to_cells(mesh);

  // Neighbours of each node: the nodes of its cells, sorted and unique. A node in no cell (a
  // stray geometry point) still gets itself, so that its rows hold a diagonal entry.
  std::vector<std::int32_t> offsets(num_nodes + 1, 0);
  std::vector<std::int32_t> neighbours;
  std::vector<std::int32_t> scratch;
  for (std::int32_t b = 0; b < num_nodes; ++b) {
    scratch.assign(1, b);
    for (const std::int32_t* c = cells_of.begin(b); c != cells_of.end(b); ++c) {
      const std::int32_t* nodes = mesh.cell(*c);
      scratch.insert(scratch.end(), nodes, nodes + nodes_per_cell);
    }
    std::sort(scratch.begin(), scratch.end());
    scratch.erase(std::unique(scratch.begin(), scratch.end()), scratch.end());
    neighbours.insert(neighbours.end(), scratch.begin(), scratch.end());
    offsets[b + 1] = static_cast<std::int32_t>(neighbours.size());
  }

  const std::int64_t nnz = static_cast<std::int64_t>(neighbours.size()) * dim * dim;
  FSI_CHECK(nnz < std::int64_t{2147483647},
            mesh.source << ": the solid matrix would have " << nnz
                        << " entries, beyond 32-bit indices; use a coarser solid mesh");
  outer.assign(static_cast<std::size_t>(num_nodes) * dim + 1, 0);
  inner.reserve(static_cast<std::size_t>(nnz));
  diagonal.assign(static_cast<std::size_t>(num_nodes) * dim, -1);
  for (std::int32_t b = 0; b < num_nodes; ++b) {
    for (int j = 0; j < dim; ++j) {
      const int col = dim * b + j;
      for (std::int32_t k = offsets[b]; k < offsets[b + 1]; ++k) {
        for (int i = 0; i < dim; ++i) {
          const int row = dim * neighbours[k] + i;
          if (row == col) {
            diagonal[col] = static_cast<int>(inner.size());
          }
          inner.push_back(row);
        }
      }
      outer[col + 1] = static_cast<int>(inner.size());
    }
  }

  cell_rank.resize(static_cast<std::size_t>(num_cells) * nodes_per_cell * nodes_per_cell);
  for (std::int32_t c = 0; c < num_cells; ++c) {
    const std::int32_t* nodes = mesh.cell(c);
    for (int b = 0; b < nodes_per_cell; ++b) {
      const auto first = neighbours.begin() + offsets[nodes[b]];
      const auto last = neighbours.begin() + offsets[nodes[b] + 1];
      for (int a = 0; a < nodes_per_cell; ++a) {
        const auto it = std::lower_bound(first, last, nodes[a]);
        FSI_ASSERT(it != last && *it == nodes[a], "node " << nodes[a] << " of cell " << c
                                                          << " is not a neighbour of node "
                                                          << nodes[b]);
        cell_rank[(static_cast<std::size_t>(c) * nodes_per_cell + b) * nodes_per_cell + a] =
            static_cast<std::int32_t>(it - first);
      }
    }
  }
}

SparseMatrix NodeBlockPattern::make_matrix() const {
  const int n = num_dofs();
  SparseMatrix A(n, n);
  A.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
  std::copy(outer.begin(), outer.end(), A.outerIndexPtr());
  std::copy(inner.begin(), inner.end(), A.innerIndexPtr());
  std::fill(A.valuePtr(), A.valuePtr() + inner.size(), 0.0);
  return A;
}

}  // namespace fsi::solid::detail
