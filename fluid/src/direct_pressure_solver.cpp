// Sparse direct pressure solver: CHOLMOD Cholesky of the whole matrix on rank 0, factored once.
#include <cholmod.h>

#include <chrono>
#include <cmath>

#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "fsi/fluid/pressure_solver.hpp"

namespace fsi::fluid {
namespace {

class DirectPressureSolver final : public PressureSolver {
 public:
  DirectPressureSolver(const DistributedCsr& a, bool supernodal)
      : comm_(a.comm), num_rows_(a.num_rows), supernodal_(supernodal) {
    const auto t0 = std::chrono::steady_clock::now();
    rank_ = common::comm_rank(comm_);
    const int size = common::comm_size(comm_);
    // Rows are rank-contiguous, so gathering them in rank order gives the global CSR.
    const int nnz = static_cast<int>(a.columns.size());
    row_counts_.resize(static_cast<std::size_t>(size));
    std::vector<int> nnz_counts(static_cast<std::size_t>(size));
    MPI_Gather(&num_rows_, 1, MPI_INT, row_counts_.data(), 1, MPI_INT, 0, comm_);
    MPI_Gather(&nnz, 1, MPI_INT, nnz_counts.data(), 1, MPI_INT, 0, comm_);
    row_displs_ = displacements(row_counts_);
    const std::vector<int> nnz_displs = displacements(nnz_counts);
    std::vector<int> row_nnz(static_cast<std::size_t>(num_rows_));
    for (int i = 0; i < num_rows_; ++i) row_nnz[i] = a.offsets[i + 1] - a.offsets[i];
    std::vector<int> local_columns(a.columns.begin(), a.columns.end());
    const auto n = static_cast<std::size_t>(a.num_global_rows);
    std::vector<int> all_row_nnz(rank_ == 0 ? n : 0);
    const std::size_t total_nnz =
        rank_ == 0 ? static_cast<std::size_t>(nnz_displs.back() + nnz_counts.back()) : 0;
    std::vector<int> all_columns(total_nnz);
    std::vector<double> all_values(total_nnz);
    MPI_Gatherv(row_nnz.data(), num_rows_, MPI_INT, all_row_nnz.data(), row_counts_.data(),
                row_displs_.data(), MPI_INT, 0, comm_);
    MPI_Gatherv(local_columns.data(), nnz, MPI_INT, all_columns.data(), nnz_counts.data(),
                nnz_displs.data(), MPI_INT, 0, comm_);
    MPI_Gatherv(a.values.data(), nnz, MPI_DOUBLE, all_values.data(), nnz_counts.data(),
                nnz_displs.data(), MPI_DOUBLE, 0, comm_);
    bool ok = true;
    std::string message;
    if (rank_ == 0) {
      cholmod_start(&common_);
      started_ = true;
      // Factored once, solved thousands of times: the simplicial solve has less overhead per solve
      // on the 2D DFG meshes (not yet measured apart in docs/performance.md); supernodal factors
      // faster, which matters in 3D, where the factorisation dominates the set-up.
      common_.supernodal = supernodal ? CHOLMOD_SUPERNODAL : CHOLMOD_SIMPLICIAL;
      // CSR of a symmetric matrix is the CSC of the same matrix; stype = 1 uses its upper part.
      matrix_ = cholmod_allocate_sparse(n, n, total_nnz, 1, 1, 1, CHOLMOD_REAL, &common_);
      auto* p = static_cast<int*>(matrix_->p);
      p[0] = 0;
      for (std::size_t i = 0; i < n; ++i) p[i + 1] = p[i] + all_row_nnz[i];
      std::copy(all_columns.begin(), all_columns.end(), static_cast<int*>(matrix_->i));
      std::copy(all_values.begin(), all_values.end(), static_cast<double*>(matrix_->x));
      factor_ = cholmod_analyze(matrix_, &common_);
      ok = factor_ != nullptr && cholmod_factorize(matrix_, factor_, &common_) &&
           common_.status == CHOLMOD_OK;
      if (!ok) {
        message = "CHOLMOD could not factor the pressure Laplacian (status " +
                  std::to_string(common_.status) +
                  "): the matrix is not positive definite — does every part of the domain have a "
                  "boundary condition?";
      }
      rhs_ = cholmod_zeros(n, 1, CHOLMOD_REAL, &common_);
    }
    common::collective_check(comm_, ok, message);
    stats_.setup_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  ~DirectPressureSolver() override {
    if (!started_)
      return;
    if (rhs_)
      cholmod_free_dense(&rhs_, &common_);
    if (factor_)
      cholmod_free_factor(&factor_, &common_);
    if (matrix_)
      cholmod_free_sparse(&matrix_, &common_);
    cholmod_finish(&common_);
  }

  void solve(std::span<const double> b, std::span<double> x) override {
    auto* rhs = rank_ == 0 ? static_cast<double*>(rhs_->x) : nullptr;
    MPI_Gatherv(b.data(), num_rows_, MPI_DOUBLE, rhs, row_counts_.data(), row_displs_.data(),
                MPI_DOUBLE, 0, comm_);
    double residual = 0;
    if (rank_ == 0) {
      // solve2 reuses the solution and its workspaces: no allocation per solve.
      cholmod_solve2(CHOLMOD_A, factor_, rhs_, nullptr, &solution_, nullptr, &work_y_, &work_e_,
                     &common_);
      // The residual costs one sparse product: checked every kResidualEvery solves (and the
      // first), which is enough to catch a factorisation gone wrong without paying it each time.
      if (stats_.solves % kResidualEvery == 0)
        residual = relative_residual(solution_);
    }
    MPI_Scatterv(rank_ == 0 ? solution_->x : nullptr, row_counts_.data(), row_displs_.data(),
                 MPI_DOUBLE, x.data(), num_rows_, MPI_DOUBLE, 0, comm_);
    if (stats_.solves % kResidualEvery == 0) {
      MPI_Bcast(&residual, 1, MPI_DOUBLE, 0, comm_);
      common::collective_check(comm_, std::isfinite(residual),
                               "the direct pressure solve produced non-finite values");
      stats_.last_relative_residual = residual;
      stats_.max_relative_residual = std::max(stats_.max_relative_residual, residual);
    }
    ++stats_.solves;
  }

  std::string description() const override {
    return std::string("direct (CHOLMOD ") + (supernodal_ ? "supernodal" : "simplicial") +
           " Cholesky on rank 0)";
  }

 private:
  static std::vector<int> displacements(const std::vector<int>& counts) {
    std::vector<int> d(counts.size(), 0);
    for (std::size_t k = 1; k < counts.size(); ++k) d[k] = d[k - 1] + counts[k - 1];
    return d;
  }

  // ||b - A x|| / ||b|| with A the full symmetric matrix (stype = 1 is honoured by sdmult).
  double relative_residual(cholmod_dense* x) {
    cholmod_dense* r = cholmod_copy_dense(rhs_, &common_);
    double minus_one[2] = {-1, 0}, one[2] = {1, 0};
    cholmod_sdmult(matrix_, 0, minus_one, one, x, r, &common_);
    const double rn = cholmod_norm_dense(r, 2, &common_);
    const double bn = cholmod_norm_dense(rhs_, 2, &common_);
    cholmod_free_dense(&r, &common_);
    return bn > 0 ? rn / bn : rn;
  }

  MPI_Comm comm_;
  int rank_ = 0;
  int num_rows_ = 0;
  bool supernodal_ = false;
  std::vector<int> row_counts_, row_displs_;
  cholmod_common common_{};
  bool started_ = false;
  cholmod_sparse* matrix_ = nullptr;
  cholmod_factor* factor_ = nullptr;
  cholmod_dense* rhs_ = nullptr;
  cholmod_dense* solution_ = nullptr;
  cholmod_dense* work_y_ = nullptr;
  cholmod_dense* work_e_ = nullptr;
  static constexpr std::int64_t kResidualEvery = 100;
};

}  // namespace

std::unique_ptr<PressureSolver> make_direct_pressure_solver(const DistributedCsr& matrix,
                                                            bool supernodal) {
  return std::make_unique<DirectPressureSolver>(matrix, supernodal);
}

}  // namespace fsi::fluid
