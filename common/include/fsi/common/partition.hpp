#pragma once
// Cell partitioning of a simplicial mesh: the dual graph (cells are vertices, two cells are
// adjacent when they share a facet) and a METIS k-way partition of it. METIS idx_t appears only
// inside partition.cpp; the interface speaks std::int32_t / int.
#include <cstdint>
#include <vector>

#include "fsi/common/mesh.hpp"

namespace fsi::common {

/// @brief Dual graph of the mesh: for each cell, the cells sharing a facet with it.
///
/// Facets are identified by their corner vertices only (2 for triangles, 3 for tetrahedra), so tri6
/// and tet10 meshes give the same graph as their linear counterparts. Neighbours of each cell are
/// sorted by cell index. Throws fsi::common::Error (naming mesh.source) when a facet is shared by
/// more than two cells (a non-manifold mesh).
Adjacency dual_graph(const Mesh& mesh);

/// @brief Partition the cells into num_parts parts; returns the part (0 .. num_parts-1) of each
/// cell.
///
/// num_parts == 1 gives all zeros without calling METIS. Otherwise METIS_PartGraphKway on
/// dual_graph(mesh) with a fixed seed, so the result depends only on the mesh and num_parts (the
/// same on every rank and every run). Parts may be empty when num_parts exceeds what METIS can
/// balance on a tiny mesh; callers must cope with empty parts. Throws fsi::common::Error when
/// num_parts < 1 or METIS reports an error.
std::vector<int> partition_cells(const Mesh& mesh, int num_parts);

}  // namespace fsi::common
