// Directory-based resolution of solid nodes nobody owns (unowned_nodes.hpp).
#include "transfer/unowned_nodes.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"

namespace fsi::coupler::detail {
namespace {

struct Record {
  std::int64_t id;
  std::int64_t owned;
  std::int64_t global_cell;
  std::int64_t index;  ///< position in the sender's received list
  double distance;
  double x[3];
};

// Personalised all-to-all of records (setup of counts, then the bytes).
std::vector<Record> all_to_all(MPI_Comm comm, const std::vector<std::vector<Record>>& outgoing,
                               std::vector<int>& source_rank) {
  const int size = common::comm_size(comm);
  std::vector<int> send_counts(size), recv_counts(size), send_offsets(size + 1, 0),
      recv_offsets(size + 1, 0);
  for (int r = 0; r < size; ++r) {
    send_counts[r] = static_cast<int>(outgoing[r].size() * sizeof(Record));
  }
  MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, comm);
  for (int r = 0; r < size; ++r) {
    send_offsets[r + 1] = send_offsets[r] + send_counts[r];
    recv_offsets[r + 1] = recv_offsets[r] + recv_counts[r];
  }
  std::vector<Record> send(static_cast<std::size_t>(send_offsets[size]) / sizeof(Record));
  for (int r = 0, pos = 0; r < size; ++r) {
    for (const Record& rec : outgoing[r]) send[pos++] = rec;
  }
  std::vector<Record> recv(static_cast<std::size_t>(recv_offsets[size]) / sizeof(Record));
  MPI_Alltoallv(send.data(), send_counts.data(), send_offsets.data(), MPI_BYTE, recv.data(),
                recv_counts.data(), recv_offsets.data(), MPI_BYTE, comm);
  source_rank.clear();
  for (int r = 0; r < size; ++r) {
    source_rank.insert(source_rank.end(), static_cast<std::size_t>(recv_counts[r]) / sizeof(Record),
                       r);
  }
  return recv;
}

}  // namespace

std::vector<std::size_t> resolve_unowned(MPI_Comm comm, int dim,
                                         const std::vector<ReceivedNode>& received,
                                         const LocationSettings& settings,
                                         std::int64_t num_solid_nodes) {
  const int size = common::comm_size(comm);
  std::vector<std::vector<Record>> outgoing(static_cast<std::size_t>(size));
  for (std::size_t i = 0; i < received.size(); ++i) {
    const ReceivedNode& n = received[i];
    Record rec{n.id,       n.owned ? 1 : 0,         n.global_cell, static_cast<std::int64_t>(i),
               n.distance, {n.x[0], n.x[1], n.x[2]}};
    outgoing[static_cast<std::size_t>(n.id % size)].push_back(rec);
  }
  std::vector<int> from;
  std::vector<Record> records = all_to_all(comm, outgoing, from);

  // Directory: group the records of each node; pick a winner for the unowned ones.
  std::vector<std::size_t> order(records.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return records[a].id < records[b].id; });
  std::vector<std::vector<Record>> replies(static_cast<std::size_t>(size));
  std::vector<const Record*> outside;
  std::int64_t seen = 0;
  for (std::size_t a = 0; a < order.size();) {
    std::size_t b = a;
    int owners = 0;
    std::size_t best = order[a];
    while (b < order.size() && records[order[b]].id == records[order[a]].id) {
      const Record& r = records[order[b]];
      owners += static_cast<int>(r.owned);
      const Record& w = records[best];
      if (r.distance < w.distance || (r.distance == w.distance && r.global_cell < w.global_cell)) {
        best = order[b];
      }
      ++b;
    }
    ++seen;
    FSI_ASSERT(owners <= 1, "solid node " << records[order[a]].id << " is owned by " << owners
                                          << " fluid ranks");
    if (owners == 0) {
      if (settings.outside == OutsidePolicy::nearest && std::isfinite(records[best].distance)) {
        replies[from[best]].push_back(records[best]);
      } else {
        outside.push_back(&records[order[a]]);
      }
    }
    a = b;
  }

  std::int64_t counts[2] = {static_cast<std::int64_t>(outside.size()), seen};
  MPI_Allreduce(MPI_IN_PLACE, counts, 2, MPI_INT64_T, MPI_SUM, comm);
  std::ostringstream os;
  if (!outside.empty()) {
    os << counts[0] << " solid node(s) lie outside the fluid mesh (in no fluid cell within the "
       << "barycentric tolerance " << settings.barycentric_tolerance;
    if (settings.outside == OutsidePolicy::nearest) {
      os << ", and no cell within outside_distance " << settings.outside_distance;
    }
    os << "), e.g.";
    for (std::size_t i = 0; i < outside.size() && i < 5; ++i) {
      os << (i ? ";" : "") << " solid node " << outside[i]->id << " at (";
      for (int k = 0; k < dim; ++k) os << (k ? ", " : "") << outside[i]->x[k];
      os << ")";
    }
    os << ". Check the solid's placement in the fluid domain";
    if (settings.outside != OutsidePolicy::nearest) {
      os << ", or allow small overshoots with the 'nearest' outside policy";
    }
  }
  common::collective_check(comm, outside.empty(), os.str());
  common::collective_check(
      comm, counts[1] == num_solid_nodes,
      "the fluid received " + std::to_string(counts[1]) + " distinct solid nodes of " +
          std::to_string(num_solid_nodes) +
          ": the solid did not send some nodes to any fluid rank (docs/coupling-protocol.md, "
          "\"Routing\": a node in no box goes to fluid rank 0)");

  std::vector<int> unused;
  const std::vector<Record> adopted = all_to_all(comm, replies, unused);
  std::vector<std::size_t> indices;
  indices.reserve(adopted.size());
  for (const Record& r : adopted) indices.push_back(static_cast<std::size_t>(r.index));
  std::sort(indices.begin(), indices.end());
  return indices;
}

}  // namespace fsi::coupler::detail
