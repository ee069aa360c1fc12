// One layer of neighbouring ranks' cells around shared nodes (ghost_cells.hpp).
#include "transfer/ghost_cells.hpp"

#include <algorithm>
#include <cstring>
#include <map>
#include <set>
#include <unordered_map>

#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"

namespace fsi::coupler::detail {
namespace {

constexpr int tag_sharers = 1;
constexpr int tag_cells = 2;

// Post one message per destination, receive one from each source (sizes found by probing),
// complete everything. Setup-time only.
std::map<int, std::vector<std::int64_t>> exchange(
    MPI_Comm comm, const std::map<int, std::vector<std::int64_t>>& outgoing,
    const std::vector<int>& sources, int tag) {
  std::vector<MPI_Request> requests;
  requests.reserve(outgoing.size());
  for (const auto& [dest, data] : outgoing) {
    requests.emplace_back();
    MPI_Isend(data.data(), static_cast<int>(data.size()), MPI_INT64_T, dest, tag, comm,
              &requests.back());
  }
  std::map<int, std::vector<std::int64_t>> incoming;
  for (const int source : sources) {
    MPI_Status status;
    MPI_Probe(source, tag, comm, &status);
    int count = 0;
    MPI_Get_count(&status, MPI_INT64_T, &count);
    auto& data = incoming[source];
    data.resize(static_cast<std::size_t>(count));
    MPI_Recv(data.data(), count, MPI_INT64_T, source, tag, comm, MPI_STATUS_IGNORE);
  }
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
  return incoming;
}

// For every local node, all ranks that hold it (sorted), this rank included; empty = only here.
std::vector<std::vector<int>> node_sharers(const common::DistributedMesh& mesh, MPI_Comm comm) {
  const common::HaloPattern& halo = mesh.halo;
  const int me = common::comm_rank(comm);
  std::vector<std::vector<int>> sharers(static_cast<std::size_t>(mesh.num_local_nodes()));
  for (std::size_t k = 0; k < halo.send_ranks.size(); ++k) {
    for (std::int32_t j = halo.send_offsets[k]; j < halo.send_offsets[k + 1]; ++j) {
      sharers[halo.send_indices[j]].push_back(halo.send_ranks[k]);
    }
  }
  for (auto& s : sharers) {
    if (s.empty())
      continue;
    s.push_back(me);
    std::sort(s.begin(), s.end());
  }
  // Owners tell each ghost holder the full sharer list, node by node in the pattern's order.
  std::map<int, std::vector<std::int64_t>> outgoing;
  for (std::size_t k = 0; k < halo.send_ranks.size(); ++k) {
    auto& data = outgoing[halo.send_ranks[k]];
    for (std::int32_t j = halo.send_offsets[k]; j < halo.send_offsets[k + 1]; ++j) {
      const auto& s = sharers[halo.send_indices[j]];
      data.push_back(static_cast<std::int64_t>(s.size()));
      data.insert(data.end(), s.begin(), s.end());
    }
  }
  const auto incoming = exchange(comm, outgoing, halo.recv_ranks, tag_sharers);
  for (std::size_t k = 0; k < halo.recv_ranks.size(); ++k) {
    const auto& data = incoming.at(halo.recv_ranks[k]);
    std::size_t pos = 0;
    for (std::int32_t j = halo.recv_offsets[k]; j < halo.recv_offsets[k + 1]; ++j) {
      FSI_ASSERT(pos < data.size(), "sharer message too short");
      const auto n = static_cast<std::size_t>(data[pos++]);
      auto& s = sharers[halo.recv_indices[j]];
      s.assign(data.begin() + static_cast<std::ptrdiff_t>(pos),
               data.begin() + static_cast<std::ptrdiff_t>(pos + n));
      pos += n;
    }
  }
  return sharers;
}

}  // namespace

GhostCells exchange_ghost_cells(const common::DistributedMesh& mesh, MPI_Comm comm) {
  const common::Mesh& local = mesh.local;
  const int dim = local.dim;
  const int nv = dim + 1;
  const int me = common::comm_rank(comm);
  const auto sharers = node_sharers(mesh, comm);

  // For every rank sharing a node with us: our owned cells touching nodes it shares.
  std::map<int, std::set<std::int32_t>> cells_for;
  for (std::int32_t c = 0; c < mesh.num_owned_cells; ++c) {
    const std::int32_t* nodes = local.cell(c);
    for (int i = 0; i < nv; ++i) {
      for (const int r : sharers[nodes[i]]) {
        if (r != me)
          cells_for[r].insert(c);
      }
    }
  }
  std::set<int> neighbours;
  for (const auto& s : sharers) {
    for (const int r : s) {
      if (r != me)
        neighbours.insert(r);
    }
  }
  // Message per neighbour: per cell its global index, then each vertex's global index and its
  // coordinates bit for bit (doubles travel as their int64 bit patterns).
  std::map<int, std::vector<std::int64_t>> outgoing;
  for (const int r : neighbours) {
    auto& data = outgoing[r];
    for (const std::int32_t c : cells_for[r]) {
      data.push_back(mesh.global_cell[c]);
      const std::int32_t* nodes = local.cell(c);
      for (int i = 0; i < nv; ++i) {
        data.push_back(mesh.global_node[nodes[i]]);
        for (int k = 0; k < dim; ++k) {
          std::int64_t bits = 0;
          std::memcpy(&bits, local.node(nodes[i]) + k, sizeof(double));
          data.push_back(bits);
        }
      }
    }
  }
  const std::vector<int> sources(neighbours.begin(), neighbours.end());
  const auto incoming = exchange(comm, outgoing, sources, tag_cells);

  std::unordered_map<std::int64_t, std::int32_t> local_of_global;
  local_of_global.reserve(mesh.global_node.size());
  for (std::size_t i = 0; i < mesh.global_node.size(); ++i) {
    local_of_global.emplace(mesh.global_node[i], static_cast<std::int32_t>(i));
  }
  GhostCells ghosts;
  ghosts.dim = dim;
  std::vector<std::pair<std::int32_t, std::int32_t>> touches;  // (local node, ghost cell)
  const std::size_t per_cell = 1 + static_cast<std::size_t>(nv) * (1 + dim);
  for (const auto& [rank, data] : incoming) {
    FSI_ASSERT(data.size() % per_cell == 0, "ghost cell message of " << data.size() << " words");
    for (std::size_t pos = 0; pos < data.size(); pos += per_cell) {
      const auto g = static_cast<std::int32_t>(ghosts.global_cell.size());
      ghosts.global_cell.push_back(data[pos]);
      ghosts.owner.push_back(rank);
      for (int i = 0; i < nv; ++i) {
        const std::size_t v = pos + 1 + static_cast<std::size_t>(i) * (1 + dim);
        for (int k = 0; k < dim; ++k) {
          double x = 0;
          std::memcpy(&x, &data[v + 1 + k], sizeof(double));
          ghosts.vertices.push_back(x);
        }
        const auto it = local_of_global.find(data[v]);
        if (it != local_of_global.end())
          touches.emplace_back(it->second, g);
      }
    }
  }
  std::sort(touches.begin(), touches.end());
  ghosts.node_cells.offsets.assign(static_cast<std::size_t>(mesh.num_local_nodes()) + 1, 0);
  for (const auto& [node, g] : touches) ++ghosts.node_cells.offsets[node + 1];
  for (std::int32_t i = 0; i < mesh.num_local_nodes(); ++i) {
    ghosts.node_cells.offsets[i + 1] += ghosts.node_cells.offsets[i];
  }
  for (const auto& t : touches) ghosts.node_cells.items.push_back(t.second);
  return ghosts;
}

}  // namespace fsi::coupler::detail
