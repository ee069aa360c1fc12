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
  LinearSolverKind kind;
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
};

LinearSolver::LinearSolver(LinearSolverKind kind) : impl_(std::make_unique<Impl>()) {
  impl_->kind = kind;
}
LinearSolver::~LinearSolver() = default;
LinearSolver::LinearSolver(LinearSolver&&) noexcept = default;
LinearSolver& LinearSolver::operator=(LinearSolver&&) noexcept = default;

LinearSolverKind LinearSolver::kind() const {
  return impl_->kind;
}

void LinearSolver::factor(const SparseMatrix& K) {
  FSI_ASSERT(K.isCompressed() && K.rows() == K.cols(), "a square compressed matrix is needed");
  Impl& s = *impl_;
  if (!s.same_pattern(K)) {
    s.reset();
  }
  const bool analyse = s.analysed_nonzeros < 0;
  if (s.kind == LinearSolverKind::cholmod) {
    if (analyse) {
      s.cholmod.emplace();
      s.cholmod->analyzePattern(K);
    }
    s.cholmod->factorize(K);
    if (s.cholmod->info() == Eigen::Success) {
      s.remember_pattern(K);
      return;
    }
    fsi::common::log::warning(
        "linear solver: CHOLMOD found the matrix not positive definite (past a limit point, or "
        "an unsymmetric load); switching to UMFPACK LU for the rest of the run");
    s.reset();
    s.kind = LinearSolverKind::umfpack;
    factor(K);
    return;
  }
  if (s.kind == LinearSolverKind::umfpack) {
    if (analyse) {
      s.umfpack.emplace();
      s.umfpack->analyzePattern(K);
    }
    s.umfpack->factorize(K);
    FSI_CHECK(s.umfpack->info() == Eigen::Success, "linear solver: UMFPACK could not factor the "
                                                       << K.rows() << " x " << K.cols()
                                                       << " tangent (singular matrix: is the "
                                                          "solid held against rigid motion?)");
  } else {
    if (analyse) {
      s.sparse_lu.emplace();
      s.sparse_lu->analyzePattern(K);
    }
    s.sparse_lu->factorize(K);
    FSI_CHECK(s.sparse_lu->info() == Eigen::Success,
              "linear solver: SparseLU could not factor the tangent: "
                  << s.sparse_lu->lastErrorMessage());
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
  switch (s.kind) {
    case LinearSolverKind::cholmod: xv = s.cholmod->solve(bv); break;
    case LinearSolverKind::umfpack: xv = s.umfpack->solve(bv); break;
    case LinearSolverKind::sparse_lu: xv = s.sparse_lu->solve(bv); break;
  }
}

}  // namespace fsi::solid
