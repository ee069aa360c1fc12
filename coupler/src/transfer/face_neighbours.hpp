#pragma once
// For each owned cell and each of its facets, the owned cell on the other side (or -1): the graph
// the point-location walk moves on.
#include <cstdint>
#include <vector>

#include "fsi/common/mesh.hpp"

namespace fsi::coupler::detail {

/// @brief neighbour[(dim+1)*c + i] is the cell across the facet of c opposite its vertex i, or -1
/// on the boundary of the first num_cells cells (a mesh boundary or a partition boundary).
std::vector<std::int32_t> face_neighbours(const common::Mesh& mesh, std::int32_t num_cells);

}  // namespace fsi::coupler::detail
