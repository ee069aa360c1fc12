#pragma once
// Solvers for the pressure Poisson problem of the projection (Oks et al. 2022, eqs. 19, 22 with L
// of eq. 24):
//
//   K_p Phi = b,   K_p = (grad N_a, grad N_b)  (= -L),
//
// restricted to the nodes where Phi is free: rows and columns of outlet (Dirichlet) nodes are
// removed by the caller (PressureSystem), which also pins one node when no outlet exists so that
// the matrix is always symmetric positive definite. The matrix never changes on the fixed Eulerian
// mesh: each solver factors or sets up its preconditioner once, in its constructor.
//
// Rows are distributed: rank r owns the contiguous global rows [first_row, first_row + num_rows),
// in rank order (so rank 0's rows come first).
#include <mpi.h>

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace fsi::fluid {

struct PressureSolverSettings;

/// @brief The owned rows of the SPD pressure matrix in global, rank-contiguous numbering.
struct DistributedCsr {
  MPI_Comm comm = MPI_COMM_NULL;
  std::int64_t first_row = 0;
  std::int32_t num_rows = 0;
  std::int64_t num_global_rows = 0;
  std::vector<std::int32_t> offsets{0};  ///< num_rows + 1
  std::vector<std::int64_t> columns;     ///< global columns, sorted within each row
  std::vector<double> values;
};

/// @brief Counters of one solver over a run (identical on every rank).
struct PressureSolveStats {
  std::int64_t solves = 0;
  std::int64_t total_iterations = 0;  ///< 0 for the direct solver
  int last_iterations = 0;
  int max_iterations = 0;
  double last_relative_residual = 0.0;  ///< ||b - A x|| / ||b|| after the last solve
  double max_relative_residual = 0.0;
  double setup_seconds = 0.0;  ///< factorisation / AMG set-up time
};

/// @brief One interface for the direct and the iterative pressure solver.
class PressureSolver {
 public:
  virtual ~PressureSolver() = default;
  /// @brief Solve A x = b on the owned rows. On entry x holds the initial guess (the previous
  /// pressure: warm start for the iterative solver, ignored by the direct one); on exit the
  /// solution. Throws fsi::common::Error on every rank when the iterative solver does not reach its
  /// tolerance within its iteration limit (naming both), or a solve produces non-finite values.
  /// @note Collective.
  virtual void solve(std::span<const double> b, std::span<double> x) = 0;
  /// @brief "direct (CHOLMOD on rank 0)", "amg_cg (hypre BoomerAMG + PCG)".
  virtual std::string description() const = 0;
  const PressureSolveStats& stats() const { return stats_; }

 protected:
  PressureSolveStats stats_;
};

/// @brief Sparse Cholesky (CHOLMOD) of the whole matrix on rank 0, factored once; each solve
/// gathers b to rank 0 and scatters x back. supernodal: CHOLMOD's supernodal factor (faster to
/// factor, slower to solve on small 2D meshes) instead of the simplicial one. The residual
/// ||b - A x|| / ||b|| is checked on the first solve and every 100th. @note Collective.
std::unique_ptr<PressureSolver> make_direct_pressure_solver(const DistributedCsr& matrix,
                                                            bool supernodal = false);

/// @brief hypre PCG preconditioned by BoomerAMG, distributed over the rows' owners (IJ interface),
/// set up once; warm-started from x. @note Collective.
std::unique_ptr<PressureSolver> make_amg_cg_pressure_solver(const DistributedCsr& matrix,
                                                            double relative_tolerance,
                                                            int max_iterations,
                                                            bool log_every_solve);

/// @brief The solver named by the settings. @note Collective.
std::unique_ptr<PressureSolver> make_pressure_solver(const PressureSolverSettings& settings,
                                                     const DistributedCsr& matrix);

}  // namespace fsi::fluid
