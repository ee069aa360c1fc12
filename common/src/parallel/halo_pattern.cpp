// Building the halo pattern: each rank asks the owners of its ghosts for them (DOLFINx IndexMap
// style), so that the pattern depends only on the ghosts' global indices and owners.
#include <algorithm>
#include <cstddef>
#include <sstream>
#include <unordered_map>

#include "fsi/common/error.hpp"
#include "fsi/common/halo_exchange.hpp"
#include "fsi/common/mpi_utils.hpp"

namespace fsi::common {
namespace {

constexpr int kRequestTag = 1;

/// A duplicate of comm, freed when the last HaloPattern copy holding it goes away.
std::shared_ptr<MPI_Comm> duplicate(MPI_Comm comm) {
  auto* dup = new MPI_Comm(MPI_COMM_NULL);
  MPI_Comm_dup(comm, dup);
  return std::shared_ptr<MPI_Comm>(dup, [](MPI_Comm* c) {
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (finalized == 0 && *c != MPI_COMM_NULL) {
      MPI_Comm_free(c);
    }
    delete c;
  });
}

/// Message describing the first invalid ghost owner, or empty when all are valid.
std::string check_ghost_owners(std::span<const int> ghost_owner, int rank, int size) {
  for (std::size_t g = 0; g < ghost_owner.size(); ++g) {
    if (ghost_owner[g] < 0 || ghost_owner[g] >= size || ghost_owner[g] == rank) {
      std::ostringstream os;
      os << "halo pattern: ghost " << g << " names rank " << ghost_owner[g]
         << " as its owner (expected another rank in [0, " << size << "))";
      return os.str();
    }
  }
  return {};
}

/// Ghost local indices grouped by owner (ascending owner, local order within an owner).
void group_ghosts_by_owner(HaloPattern& pattern, std::span<const int> ghost_owner) {
  std::vector<std::int32_t> order(ghost_owner.size());
  for (std::size_t g = 0; g < order.size(); ++g) {
    order[g] = static_cast<std::int32_t>(g);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::int32_t a, std::int32_t b) { return ghost_owner[a] < ghost_owner[b]; });
  for (const std::int32_t g : order) {
    const int owner = ghost_owner[g];
    if (pattern.recv_ranks.empty() || pattern.recv_ranks.back() != owner) {
      pattern.recv_ranks.push_back(owner);
      pattern.recv_offsets.push_back(pattern.recv_offsets.back());
    }
    pattern.recv_indices.push_back(pattern.num_owned + g);
    ++pattern.recv_offsets.back();
  }
}

}  // namespace

std::vector<int> HaloPattern::neighbour_ranks() const {
  std::vector<int> ranks = send_ranks;
  ranks.insert(ranks.end(), recv_ranks.begin(), recv_ranks.end());
  std::sort(ranks.begin(), ranks.end());
  ranks.erase(std::unique(ranks.begin(), ranks.end()), ranks.end());
  return ranks;
}

HaloPattern make_halo_pattern(MPI_Comm comm, std::int32_t num_owned,
                              std::span<const std::int64_t> global_index,
                              std::span<const int> ghost_owner) {
  const int rank = comm_rank(comm);
  const int size = comm_size(comm);
  std::string problem = check_ghost_owners(ghost_owner, rank, size);
  if (problem.empty() && global_index.size() != num_owned + ghost_owner.size()) {
    problem = "halo pattern: " + std::to_string(global_index.size()) + " global indices for " +
              std::to_string(num_owned) + " owned entries and " +
              std::to_string(ghost_owner.size()) + " ghosts";
  }
  collective_check(comm, problem.empty(), problem);

  HaloPattern pattern;
  pattern.comm_owner = duplicate(comm);
  pattern.comm = *pattern.comm_owner;
  pattern.num_owned = num_owned;
  pattern.num_ghosts = static_cast<std::int32_t>(ghost_owner.size());
  group_ghosts_by_owner(pattern, ghost_owner);

  // How many ghosts each rank asks of each owner.
  std::vector<int> asked_of(size, 0), asked_by(size, 0);
  for (std::size_t k = 0; k < pattern.recv_ranks.size(); ++k) {
    asked_of[pattern.recv_ranks[k]] = pattern.recv_offsets[k + 1] - pattern.recv_offsets[k];
  }
  MPI_Alltoall(asked_of.data(), 1, MPI_INT, asked_by.data(), 1, MPI_INT, pattern.comm);
  for (int r = 0; r < size; ++r) {
    if (asked_by[r] > 0) {
      pattern.send_ranks.push_back(r);
      pattern.send_offsets.push_back(pattern.send_offsets.back() + asked_by[r]);
    }
  }

  // The requests: global indices, in the asking rank's ghost order.
  std::vector<std::int64_t> my_requests(pattern.recv_indices.size());
  for (std::size_t i = 0; i < my_requests.size(); ++i) {
    my_requests[i] = global_index[pattern.recv_indices[i]];
  }
  std::vector<std::int64_t> requested(static_cast<std::size_t>(pattern.send_offsets.back()));
  std::vector<MPI_Request> requests;
  for (std::size_t k = 0; k < pattern.send_ranks.size(); ++k) {
    requests.emplace_back();
    MPI_Irecv(requested.data() + pattern.send_offsets[k],
              pattern.send_offsets[k + 1] - pattern.send_offsets[k], MPI_INT64_T,
              pattern.send_ranks[k], kRequestTag, pattern.comm, &requests.back());
  }
  for (std::size_t k = 0; k < pattern.recv_ranks.size(); ++k) {
    requests.emplace_back();
    MPI_Isend(my_requests.data() + pattern.recv_offsets[k],
              pattern.recv_offsets[k + 1] - pattern.recv_offsets[k], MPI_INT64_T,
              pattern.recv_ranks[k], kRequestTag, pattern.comm, &requests.back());
  }
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);

  // Owner side: translate each requested global index to the owned local index.
  std::unordered_map<std::int64_t, std::int32_t> owned_local;
  owned_local.reserve(static_cast<std::size_t>(num_owned));
  for (std::int32_t i = 0; i < num_owned; ++i) {
    owned_local.emplace(global_index[i], i);
  }
  problem.clear();
  pattern.send_indices.reserve(requested.size());
  for (std::size_t k = 0; k < pattern.send_ranks.size() && problem.empty(); ++k) {
    for (std::int32_t i = pattern.send_offsets[k]; i < pattern.send_offsets[k + 1]; ++i) {
      const auto it = owned_local.find(requested[i]);
      if (it == owned_local.end()) {
        problem = "halo pattern: rank " + std::to_string(pattern.send_ranks[k]) +
                  " holds global index " + std::to_string(requested[i]) +
                  " as a ghost owned by rank " + std::to_string(rank) + ", which does not own it";
        break;
      }
      pattern.send_indices.push_back(it->second);
    }
  }
  collective_check(comm, problem.empty(), problem);
  return pattern;
}

}  // namespace fsi::common
