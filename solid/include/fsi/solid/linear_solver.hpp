#pragma once
// Sparse direct solution of the Newton systems K du = -r of the solid.
//
// The solid is small (Oks et al. 2022, §2.4: ~1/200 of the fluid) and its tangent changes every
// Newton iteration, so a direct factorisation with the symbolic analysis (fill-reducing ordering)
// done once per sparsity pattern and a numeric factorisation per iteration is the right tool. Three
// back-ends:
//  * cholmod   — CHOLMOD supernodal LL^T (SuiteSparse): for symmetric positive definite tangents
//                (dead loads, Newmark's K + M / (beta dt^2)); if the factorisation reports the
//                matrix is not positive definite (past a limit point, or an unsymmetric
//                follower-pressure load stiffness), the solver falls back to UMFPACK once and says
//                so in the log;
//  * umfpack   — UMFPACK LU (SuiteSparse): any non-singular matrix;
//  * sparse_lu — Eigen's own SparseLU: no SuiteSparse needed; slower (see docs/performance.md).
#include <Eigen/SparseCore>
#include <memory>
#include <span>
#include <string>

namespace fsi::solid {

/// Compressed-column sparse matrix used for the tangent and the mass (int32 indices).
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

enum class LinearSolverKind { cholmod, umfpack, sparse_lu };

/// "cholmod" / "umfpack" / "sparse_lu".
const char* linear_solver_name(LinearSolverKind kind);
/// Parse a name as above; throws fsi::common::Error naming `where` and the valid names.
LinearSolverKind parse_linear_solver(const std::string& name, const std::string& where);

/// @brief A sparse direct solver that keeps its symbolic analysis across numeric factorisations.
class LinearSolver {
 public:
  explicit LinearSolver(LinearSolverKind kind);
  ~LinearSolver();
  LinearSolver(LinearSolver&&) noexcept;
  LinearSolver& operator=(LinearSolver&&) noexcept;

  /// @brief Factor K. The ordering is computed on the first call and whenever the pattern changes.
  /// Throws fsi::common::Error when K is numerically singular.
  void factor(const SparseMatrix& K);
  /// @brief x = K^-1 b with the last factored K. b and x may not alias.
  void solve(std::span<const double> b, std::span<double> x);

  /// The back-end that holds the last factorisation (umfpack after a CHOLMOD fallback).
  LinearSolverKind kind() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fsi::solid
