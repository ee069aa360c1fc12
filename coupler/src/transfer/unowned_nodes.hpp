#pragma once
// The rare path of point location: solid nodes that no fluid rank owns after the local search
// (the cheap check is one MPI_Allreduce of the owned count per step). Every fluid rank reports
// every node it received to a directory rank (id mod size); the directory sees, per node, whether
// anyone owns it and every rank's nearest-cell candidate, then either picks the nearest candidate
// (OutsidePolicy::nearest; ties to the smallest global cell) or reports the node as outside.
#include <mpi.h>

#include <cstdint>
#include <vector>

#include "fsi/coupler/settings.hpp"

namespace fsi::coupler::detail {

/// @brief One node this rank received, as the directory needs to see it.
struct ReceivedNode {
  std::int64_t id = 0;
  bool owned = false;             ///< this rank owns it
  double distance = 0;            ///< nearest candidate's distance (+inf: none)
  std::int64_t global_cell = -1;  ///< nearest candidate's cell
  double x[3] = {0, 0, 0};
};

/// @brief Decide the unowned nodes: returns the indices (into received) this rank adopts.
///
/// Throws fsi::common::Error on every rank when a node is in no cell and has no candidate (or the
/// policy is error), naming up to five such nodes with their positions and the total count.
/// @note Collective over comm.
std::vector<std::size_t> resolve_unowned(MPI_Comm comm, int dim,
                                         const std::vector<ReceivedNode>& received,
                                         const LocationSettings& settings,
                                         std::int64_t num_solid_nodes);

}  // namespace fsi::coupler::detail
