#include "fsi/solid/linear_solver.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseLU>
#include <Eigen/UmfPackSupport>
#include <algorithm>
#include <optional>

#include "fsi/common/error.hpp"
#include "fsi/common/log.hpp"

namespace fsi::solid {

const char* linear_solver_name(LinearSolverKind kind) {
  switch (kind) {
    case LinearSolverKind::cholmod: return "cholmod";
    case LinearSolverKind::umfpack: return "umfpack";
    case LinearSolverKind::sparse_lu: return "sparse_lu";
  }
  return "?";
}

LinearSolverKind parse_linear_solver(const std::string& name, const std::string& where) {
  for (const LinearSolverKind kind :
       {LinearSolverKind::cholmod, LinearSolverKind::umfpack, LinearSolverKind::sparse_lu}) {
    if (name == linear_solver_name(kind)) {
      return kind;
    }
  }
  FSI_FAIL(where << ": unknown linear solver '" << name
                 << "' (expected one of: cholmod, umfpack, sparse_lu)");
}

struct LinearSolver::Impl {
  LinearSolverKind kind;    ///< what was asked for
  LinearSolverKind active;  ///< what holds the current factorisation
  bool warned = false;      ///< the CHOLMOD fallback was reported
  std::optional<Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower>> cholmod;
  std::optional<Eigen::UmfPackLU<SparseMatrix>> umfpack;
  std::optional<Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>>> sparse_lu;
  std::vector<int> analysed_outer;  ///< column starts of the analysed pattern
  Eigen::Index analysed_nonzeros = -1;

  bool same_pattern(const SparseMatrix& K) const {
    return K.nonZeros() == analysed_nonzeros &&
           static_cast<std::size_t>(K.outerSize() + 1) == analysed_outer.size() &&
           std::equal(analysed_outer.begin(), analysed_outer.end(), K.outerIndexPtr());
  }
  void remember_pattern(const SparseMatrix& K) {
    analysed_outer.assign(K.outerIndexPtr(), K.outerIndexPtr() + K.outerSize() + 1);
    analysed_nonzeros = K.nonZeros();
  }
  void reset() {
    cholmod.reset();
    umfpack.reset();
    sparse_lu.reset();
    analysed_nonzeros = -1;
  }
  /// LL^T; false when the matrix is not positive definite.
  bool factor_cholmod(const SparseMatrix& K) {
    if (!cholmod) {
      cholmod.emplace();
      cholmod->cholmod().print = 0;  // failures are reported by us, once
      cholmod->analyzePattern(K);
    }
    cholmod->factorize(K);
    return cholmod->info() == Eigen::Success;
  }
  void factor_umfpack(const SparseMatrix& K) {
    if (!umfpack) {
      umfpack.emplace();
      // The tangent's pattern is symmetric (node blocks) and its values nearly so (a follower
      // load stiffness is small beside the material one): the symmetric strategy (AMD on A + A^T,
      // diagonal pivots preferred) fills far less than the unsymmetric default picks here.
      umfpack->umfpackControl()(UMFPACK_STRATEGY) = UMFPACK_STRATEGY_SYMMETRIC;
      umfpack->analyzePattern(K);
    }
    umfpack->factorize(K);
    FSI_CHECK(umfpack->info() == Eigen::Success,
              "linear solver: UMFPACK could not factor the "
                  << K.rows() << " x " << K.cols()
                  << " tangent (singular matrix: is the solid held against rigid motion?)");
  }
  void factor_sparse_lu(const SparseMatrix& K) {
    if (!sparse_lu) {
      sparse_lu.emplace();
      sparse_lu->analyzePattern(K);
    }
    sparse_lu->factorize(K);
    FSI_CHECK(
        sparse_lu->info() == Eigen::Success,
        "linear solver: SparseLU could not factor the tangent: " << sparse_lu->lastErrorMessage());
  }
};

LinearSolver::LinearSolver(LinearSolverKind kind) : impl_(std::make_unique<Impl>()) {
  impl_->kind = kind;
  impl_->active = kind;
}
LinearSolver::~LinearSolver() = default;
LinearSolver::LinearSolver(LinearSolver&&) noexcept = default;
LinearSolver& LinearSolver::operator=(LinearSolver&&) noexcept = default;

LinearSolverKind LinearSolver::kind() const {
  return impl_->active;
}

void LinearSolver::factor(const SparseMatrix& K) {
  FSI_ASSERT(K.isCompressed() && K.rows() == K.cols(), "a square compressed matrix is needed");
  Impl& s = *impl_;
  if (!s.same_pattern(K)) {
    s.reset();
  }
  switch (s.kind) {
    case LinearSolverKind::cholmod:
      // Positive definite in the usual case; an indefinite tangent (an iterate past a limit point,
      // compression) is factored by LU this time, and CHOLMOD is tried again next time.
      if (s.factor_cholmod(K)) {
        s.active = LinearSolverKind::cholmod;
        break;
      }
      if (!s.warned) {
        fsi::common::log::warning(
            "linear solver: a tangent is not positive definite (an iterate past a limit point or "
            "in compression); factoring such tangents with UMFPACK LU");
        s.warned = true;
      }
      s.factor_umfpack(K);
      s.active = LinearSolverKind::umfpack;
      break;
    case LinearSolverKind::umfpack:
      s.factor_umfpack(K);
      s.active = LinearSolverKind::umfpack;
      break;
    case LinearSolverKind::sparse_lu:
      s.factor_sparse_lu(K);
      s.active = LinearSolverKind::sparse_lu;
      break;
  }
  s.remember_pattern(K);
}

void LinearSolver::solve(std::span<const double> b, std::span<double> x) {
  Impl& s = *impl_;
  FSI_ASSERT(s.analysed_nonzeros >= 0, "solve() before factor()");
  FSI_ASSERT(b.size() == x.size() && b.size() + 1 == s.analysed_outer.size(),
             "sizes " << b.size() << ", " << x.size());
  const Eigen::Map<const Eigen::VectorXd> bv(b.data(), static_cast<Eigen::Index>(b.size()));
  Eigen::Map<Eigen::VectorXd> xv(x.data(), static_cast<Eigen::Index>(x.size()));
  switch (s.active) {
    case LinearSolverKind::cholmod: xv = s.cholmod->solve(bv); break;
    case LinearSolverKind::umfpack: xv = s.umfpack->solve(bv); break;
    case LinearSolverKind::sparse_lu: xv = s.sparse_lu->solve(bv); break;
  }
}

}  // namespace fsi::solid
