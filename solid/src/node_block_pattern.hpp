#pragma once
// Sparsity pattern of the solid's matrices (tangent and mass), built from the mesh connectivity.
//
// Unknowns are node-major (dof = dim * node + k) and every node couples with all the nodes of the
// cells around it in all components, so the pattern is a pattern of dim x dim node blocks: the
// column of dof (b, j) holds the rows (a, 0..dim-1) of every neighbour a of node b, in increasing
// a. This lets the assembly find the value slot of an element entry without any search:
//   slot(a, i; b, j) = outer[dim * b + j] + dim * rank(a in neighbours(b)) + i,
// with rank tabulated once per cell and node pair (cell_rank).
#include <cstdint>
#include <vector>

#include "fsi/common/mesh.hpp"
#include "fsi/solid/linear_solver.hpp"

namespace fsi::solid::detail {

struct NodeBlockPattern {
  int dim = 0;
  int nodes_per_cell = 0;
  std::vector<int> outer;  ///< CSC column starts, num_dofs + 1
  std::vector<int> inner;  ///< CSC row indices
  std::vector<std::int32_t>
      cell_rank;              ///< [c][b][a]: rank of cell node a among node b's neighbours
  std::vector<int> diagonal;  ///< value slot of each diagonal entry

  explicit NodeBlockPattern(const fsi::common::Mesh& mesh);

  std::int32_t num_dofs() const { return static_cast<std::int32_t>(outer.size()) - 1; }
  /// Slot of (row node a, component i; column node b, component j) for local nodes a, b of cell c.
  int slot(std::int32_t c, int a, int i, std::int32_t node_b, int b, int j) const {
    const std::int32_t rank =
        cell_rank[(static_cast<std::size_t>(c) * nodes_per_cell + b) * nodes_per_cell + a];
    return outer[dim * node_b + j] + dim * rank + i;
  }
  /// A matrix with this pattern and zero values.
  SparseMatrix make_matrix() const;
};

}  // namespace fsi::solid::detail
