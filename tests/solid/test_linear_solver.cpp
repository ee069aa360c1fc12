// The sparse direct solvers: each back-end solves to round-off; CHOLMOD hands an indefinite matrix
// to UMFPACK for that factorisation only and takes the next positive definite one back; a singular
// matrix is refused with a message.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "fsi/common/error.hpp"
#include "fsi/solid/linear_solver.hpp"

namespace fsi::solid {
namespace {

/// 1D Laplacian plus `shift` on the diagonal (positive definite for shift > -4 sin^2(pi/2(n+1))),
/// plus an unsymmetric part `skew` on the first super/sub-diagonals.
SparseMatrix tridiagonal(int n, double shift, double skew = 0.0) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 2.0 + shift);
    if (i + 1 < n) {
      t.emplace_back(i, i + 1, -1.0 + skew);
      t.emplace_back(i + 1, i, -1.0 - skew);
    }
  }
  SparseMatrix A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

double relative_residual(const SparseMatrix& A, const std::vector<double>& x,
                         const std::vector<double>& b) {
  const Eigen::Map<const Eigen::VectorXd> xv(x.data(), x.size()), bv(b.data(), b.size());
  return (A * xv - bv).norm() / bv.norm();
}

TEST(SolidLinearSolver, EveryBackendSolvesToRoundOff) {
  const int n = 200;
  std::vector<double> b(n), x(n);
  for (int i = 0; i < n; ++i) b[i] = std::sin(0.1 * i) + 0.5;
  for (const LinearSolverKind kind :
       {LinearSolverKind::cholmod, LinearSolverKind::umfpack, LinearSolverKind::sparse_lu}) {
    LinearSolver solver(kind);
    const SparseMatrix A = tridiagonal(n, 0.01);
    solver.factor(A);
    solver.solve(b, x);
    // cond(A) ~ 400: the residual is a few hundred eps at most.
    EXPECT_LT(relative_residual(A, x, b), 1e-12) << linear_solver_name(kind);
    EXPECT_EQ(solver.kind(), kind);
  }
}

TEST(SolidLinearSolver, CholmodHandsIndefiniteMatricesToUmfpackOneAtATime) {
  const int n = 100;
  std::vector<double> b(n, 1.0), x(n);
  LinearSolver solver(LinearSolverKind::cholmod);
  for (const double shift : {0.5, -1.0, 0.3, -1.5, 0.2}) {  // definite, indefinite, ...
    const SparseMatrix A = tridiagonal(n, shift);
    solver.factor(A);
    solver.solve(b, x);
    EXPECT_LT(relative_residual(A, x, b), 1e-12) << "shift " << shift;
    EXPECT_EQ(solver.kind(), shift > 0 ? LinearSolverKind::cholmod : LinearSolverKind::umfpack);
  }
}

TEST(SolidLinearSolver, LuSolvesUnsymmetricMatrices) {
  const int n = 80;
  std::vector<double> b(n, 1.0), x(n);
  const SparseMatrix A = tridiagonal(n, 0.2, 0.3);
  for (const LinearSolverKind kind : {LinearSolverKind::umfpack, LinearSolverKind::sparse_lu}) {
    LinearSolver solver(kind);
    solver.factor(A);
    solver.solve(b, x);
    EXPECT_LT(relative_residual(A, x, b), 1e-12) << linear_solver_name(kind);
  }
}

TEST(SolidLinearSolver, RefusesASingularMatrix) {
  std::vector<Eigen::Triplet<double>> t{{0, 0, 1.0}, {1, 1, 0.0}, {0, 1, 0.0}, {1, 0, 0.0}};
  SparseMatrix A(2, 2);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  LinearSolver solver(LinearSolverKind::umfpack);
  try {
    solver.factor(A);
    FAIL() << "expected an error";
  } catch (const fsi::common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("singular matrix"), std::string::npos) << e.what();
  }
}

TEST(SolidLinearSolver, ParsesNames) {
  EXPECT_EQ(parse_linear_solver("umfpack", "x"), LinearSolverKind::umfpack);
  EXPECT_THROW(parse_linear_solver("mumps", "solid.yaml:3:1"), fsi::common::Error);
}

}  // namespace
}  // namespace fsi::solid
