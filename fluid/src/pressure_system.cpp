// The projection's pressure problem on the distributed mesh (Oks et al. 2022, eqs. 19, 22, 24).
#include "fsi/fluid/pressure_system.hpp"

#include <algorithm>
#include <cmath>

#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "fsi/common/reductions.hpp"

namespace fsi::fluid {
namespace {

struct Triplet {
  std::int64_t row, column;
  double value;
};

// Send each triplet to the owner of its row; returns the triplets this rank owns (its own
// included).
std::vector<Triplet> route_to_owners(MPI_Comm comm, std::vector<std::vector<Triplet>>& outgoing) {
  const int size = common::comm_size(comm);
  std::vector<int> send_counts(static_cast<std::size_t>(size)),
      recv_counts(static_cast<std::size_t>(size));
  for (int r = 0; r < size; ++r)
    send_counts[r] = static_cast<int>(outgoing[r].size() * sizeof(Triplet));
  MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, comm);
  std::vector<int> send_displs(static_cast<std::size_t>(size), 0),
      recv_displs(static_cast<std::size_t>(size), 0);
  for (int r = 1; r < size; ++r) {
    send_displs[r] = send_displs[r - 1] + send_counts[r - 1];
    recv_displs[r] = recv_displs[r - 1] + recv_counts[r - 1];
  }
  std::vector<Triplet> send;
  for (auto& v : outgoing) send.insert(send.end(), v.begin(), v.end());
  std::vector<Triplet> received(static_cast<std::size_t>(recv_displs.back() + recv_counts.back()) /
                                sizeof(Triplet));
  MPI_Alltoallv(send.data(), send_counts.data(), send_displs.data(), MPI_BYTE, received.data(),
                recv_counts.data(), recv_displs.data(), MPI_BYTE, comm);
  return received;
}

}  // namespace

PressureSystem::PressureSystem(const common::DistributedMesh& mesh, const P1Operators& ops,
                               const BoundaryState& bcs, std::span<const double> lumped_mass,
                               common::HaloExchange& halo, const PressureSolverSettings& settings)
    : mesh_(mesh), ops_(ops), halo_(halo), mass_(lumped_mass.begin(), lumped_mass.end()) {
  const std::int32_t n_local = mesh.num_local_nodes();
  const std::int32_t n_owned = mesh.num_owned_nodes;
  const int rank = common::comm_rank(mesh.comm);

  // Prescribed Phi: outlet nodes; without an outlet, the node of lowest global index is pinned.
  fixed_.assign(bcs.pressure_dirichlet().begin(), bcs.pressure_dirichlet().end());
  pinned_ = !bcs.has_pressure_outlet();  // the same on every rank (one config)
  if (pinned_) {
    std::int64_t lowest = INT64_MAX;
    for (std::int32_t a = 0; a < n_owned; ++a) lowest = std::min(lowest, mesh.global_node[a]);
    lowest = common::global_min(mesh.comm, lowest);
    for (std::int32_t a = 0; a < n_local; ++a) {
      if (mesh.global_node[a] == lowest)
        fixed_[a] = 1;
    }
  }

  // Rank-contiguous global row numbers: owned rows of rank r follow those of ranks < r.
  std::int64_t first_row = 0;
  const std::int64_t owned64 = n_owned;
  MPI_Exscan(&owned64, &first_row, 1, MPI_INT64_T, MPI_SUM, mesh.comm);
  if (rank == 0)
    first_row = 0;
  num_global_rows_ = common::global_sum(mesh.comm, owned64);
  std::vector<double> row_of(static_cast<std::size_t>(n_local), 0.0);  // exact below 2^53 rows
  for (std::int32_t a = 0; a < n_owned; ++a) row_of[a] = static_cast<double>(first_row + a);
  halo_.forward(row_of, 1);

  // K_p on free rows and columns; rows of ghost nodes go to their owners.
  const LocalCsr k = ops.laplacian_matrix();
  std::vector<std::vector<Triplet>> outgoing(
      static_cast<std::size_t>(common::comm_size(mesh.comm)));
  for (std::int32_t i = 0; i < n_local; ++i) {
    if (fixed_[i])
      continue;
    const int owner = i < n_owned ? rank : mesh.ghost_owner[i - n_owned];
    for (std::int32_t p = k.offsets[i]; p < k.offsets[i + 1]; ++p) {
      const std::int32_t j = k.columns[p];
      if (fixed_[j])
        continue;  // eliminated: moved to the right-hand side in solve()
      outgoing[owner].push_back({static_cast<std::int64_t>(row_of[i]),
                                 static_cast<std::int64_t>(row_of[j]), k.values[p]});
    }
  }
  for (std::int32_t i = 0; i < n_owned; ++i) {
    if (fixed_[i])
      outgoing[rank].push_back({first_row + i, first_row + i, 1.0});  // identity row
  }
  std::vector<Triplet> mine = route_to_owners(mesh.comm, outgoing);
  std::sort(mine.begin(), mine.end(), [](const Triplet& x, const Triplet& y) {
    return x.row != y.row ? x.row < y.row : x.column < y.column;
  });
  DistributedCsr csr;
  csr.comm = mesh.comm;
  csr.first_row = first_row;
  csr.num_rows = n_owned;
  csr.num_global_rows = num_global_rows_;
  csr.offsets.assign(static_cast<std::size_t>(n_owned) + 1, 0);
  for (std::size_t p = 0; p < mine.size(); ++p) {
    const Triplet& t = mine[p];
    FSI_ASSERT(t.row >= first_row && t.row < first_row + n_owned, "triplet routed to a non-owner");
    if (p > 0 && mine[p - 1].row == t.row && mine[p - 1].column == t.column) {
      csr.values.back() += t.value;
    } else {
      csr.columns.push_back(t.column);
      csr.values.push_back(t.value);
      ++csr.offsets[static_cast<std::size_t>(t.row - first_row) + 1];
    }
  }
  for (std::int32_t i = 0; i < n_owned; ++i) csr.offsets[i + 1] += csr.offsets[i];
  solver_ = make_pressure_solver(settings, csr);

  lifting_.resize(static_cast<std::size_t>(n_local));
  b_owned_.resize(static_cast<std::size_t>(n_owned));
  x_owned_.resize(static_cast<std::size_t>(n_owned));
}

void PressureSystem::solve(std::span<double> rhs, std::span<const double> phi_dirichlet,
                           std::span<double> phi) {
  const std::int32_t n_local = mesh_.num_local_nodes();
  const std::int32_t n_owned = mesh_.num_owned_nodes;
  // Eliminated columns: rhs -= K_p(free, fixed) Phi_D, from this rank's cells (before the sum).
  bool any_value = false;
  for (std::int32_t a = 0; a < n_local; ++a) {
    lifting_[a] = fixed_[a] ? phi_dirichlet[a] : 0.0;
    any_value = any_value || lifting_[a] != 0.0;
  }
  if (pinned_)
    std::fill(lifting_.begin(), lifting_.end(), 0.0);  // the pinned value is zero
  if (any_value && !pinned_) {
    std::vector<double> product(static_cast<std::size_t>(n_local), 0.0);
    ops_.add_laplacian(lifting_, product);
    for (std::int32_t a = 0; a < n_local; ++a) rhs[a] -= product[a];
  }
  halo_.reverse_sum(rhs, 1);

  if (pinned_) {
    // Compatibility of the pure-Neumann problem: sum of the right-hand side must vanish.
    double sum = 0, mass = 0;
    for (std::int32_t a = 0; a < n_owned; ++a) {
      sum += rhs[a];
      mass += mass_[a];
    }
    double totals[2] = {sum, mass};
    common::global_sum_in_place(mesh_.comm, totals);
    for (std::int32_t a = 0; a < n_owned; ++a) rhs[a] -= mass_[a] * totals[0] / totals[1];
  }
  for (std::int32_t a = 0; a < n_owned; ++a) {
    b_owned_[a] = fixed_[a] ? (pinned_ ? 0.0 : phi_dirichlet[a]) : rhs[a];
    x_owned_[a] = fixed_[a] ? b_owned_[a] : phi[a];
  }
  solver_->solve(b_owned_, x_owned_);
  std::copy(x_owned_.begin(), x_owned_.end(), phi.begin());
  halo_.forward(phi, 1);
}

}  // namespace fsi::fluid
