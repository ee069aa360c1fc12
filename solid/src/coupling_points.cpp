// The solid's coupling points and the maps between them and its nodes (derivation in the header).
#include "fsi/solid/coupling_points.hpp"

#include <algorithm>
#include <cmath>

#include "fsi/common/basis.hpp"
#include "fsi/common/error.hpp"
#include "fsi/common/quadrature.hpp"

namespace fsi::solid {
namespace {

// N_A(xi_q) of the rule's points (row-major, nodes per cell each), and w_q |det J0| rho_0 of every
// coupling point (cell-major).
template <int Dim>
void tabulate(const common::Mesh& mesh, const common::QuadratureRule& rule, double density,
              std::vector<double>& shape, std::vector<double>& weight) {
  using Basis = common::LagrangeBasis<Dim, 2>;
  const common::BasisTabulation<Basis> table(rule);
  const int nq = table.num_points();
  shape.resize(static_cast<std::size_t>(nq) * Basis::num_nodes);
  for (int q = 0; q < nq; ++q) {
    for (int a = 0; a < Basis::num_nodes; ++a) {
      shape[static_cast<std::size_t>(q) * Basis::num_nodes + a] = table.values[q][a];
    }
  }
  weight.resize(static_cast<std::size_t>(mesh.num_cells()) * nq);
  for (std::int32_t c = 0; c < mesh.num_cells(); ++c) {
    const auto X = common::gather_cell_coordinates<Basis>(mesh.x.data(), mesh.cell(c));
    for (int q = 0; q < nq; ++q) {
      const auto map = common::IsoparametricMap<Basis>::evaluate(X, table.gradients[q]);
      weight[static_cast<std::size_t>(c) * nq + q] =
          table.weights[q] * std::abs(map.det_jacobian) * density;
    }
  }
}

}  // namespace

CouplingPoints::CouplingPoints(const SolidModel& model, CouplingPointKind kind,
                               int quadrature_degree)
    : kind_(kind),
      dim_(model.dim()),
      num_nodes_(model.num_nodes()),
      mass_solver_(LinearSolverKind::cholmod) {
  const common::Mesh& mesh = model.mesh();
  if (kind_ == CouplingPointKind::nodes) {
    num_points_ = num_nodes_;
    return;
  }
  FSI_CHECK(
      quadrature_degree >= 1 && quadrature_degree <= common::max_simplex_quadrature_degree(dim_),
      "coupling.quadrature_degree: " << quadrature_degree << " is not tabulated (expected 1 to "
                                     << common::max_simplex_quadrature_degree(dim_) << " in "
                                     << dim_ << "D)");
  const common::QuadratureRule& rule = common::simplex_quadrature(dim_, quadrature_degree);
  nodes_per_cell_ = common::nodes_per_cell(mesh.cell_type);
  points_per_cell_ = rule.num_points();
  num_points_ = static_cast<std::int64_t>(mesh.num_cells()) * points_per_cell_;
  cells_ = mesh.cells.data();
  if (dim_ == 2)
    tabulate<2>(mesh, rule, model.density(), shape_, weight_);
  else
    tabulate<3>(mesh, rule, model.density(), shape_, weight_);
  rhs_.assign(static_cast<std::size_t>(model.num_dofs()), 0.0);
  force_density_.assign(rhs_.size(), 0.0);
  mass_solver_.factor(model.consistent_mass());
}

CouplingPoints::~CouplingPoints() = default;
CouplingPoints::CouplingPoints(CouplingPoints&&) noexcept = default;
CouplingPoints& CouplingPoints::operator=(CouplingPoints&&) noexcept = default;

void CouplingPoints::positions(std::span<const double> node_positions,
                               std::span<double> point_positions) const {
  FSI_ASSERT(node_positions.size() == static_cast<std::size_t>(num_nodes_) * dim_ &&
                 point_positions.size() == static_cast<std::size_t>(num_points_) * dim_,
             "coupling points: " << node_positions.size() << " node and " << point_positions.size()
                                 << " point values for " << num_nodes_ << " nodes and "
                                 << num_points_ << " points");
  if (kind_ == CouplingPointKind::nodes) {
    std::copy(node_positions.begin(), node_positions.end(), point_positions.begin());
    return;
  }
  // x_q = sum_A N_A(xi_q) x_A: the isoparametric map of the current (deformed) cell.
  std::fill(point_positions.begin(), point_positions.end(), 0.0);
  for (std::int64_t p = 0; p < num_points_; ++p) {
    const std::int32_t* nodes = cells_ + (p / points_per_cell_) * nodes_per_cell_;
    const double* N = shape_.data() + (p % points_per_cell_) * nodes_per_cell_;
    double* x = point_positions.data() + p * dim_;
    for (int a = 0; a < nodes_per_cell_; ++a) {
      const double* xa = node_positions.data() + static_cast<std::size_t>(nodes[a]) * dim_;
      for (int k = 0; k < dim_; ++k) x[k] += N[a] * xa[k];
    }
  }
}

void CouplingPoints::gather(std::span<const double> point_values,
                            std::span<double> node_values) const {
  std::fill(node_values.begin(), node_values.end(), 0.0);
  for (std::int64_t p = 0; p < num_points_; ++p) {
    const std::int32_t* nodes = cells_ + (p / points_per_cell_) * nodes_per_cell_;
    const double* N = shape_.data() + (p % points_per_cell_) * nodes_per_cell_;
    const double* u = point_values.data() + p * dim_;
    const double w = weight_[static_cast<std::size_t>(p)];
    for (int a = 0; a < nodes_per_cell_; ++a) {
      double* b = node_values.data() + static_cast<std::size_t>(nodes[a]) * dim_;
      for (int k = 0; k < dim_; ++k) b[k] += w * N[a] * u[k];
    }
  }
}

void CouplingPoints::scatter(std::span<const double> node_values,
                             std::span<double> point_values) const {
  std::fill(point_values.begin(), point_values.end(), 0.0);
  for (std::int64_t p = 0; p < num_points_; ++p) {
    const std::int32_t* nodes = cells_ + (p / points_per_cell_) * nodes_per_cell_;
    const double* N = shape_.data() + (p % points_per_cell_) * nodes_per_cell_;
    double* F = point_values.data() + p * dim_;
    const double w = weight_[static_cast<std::size_t>(p)];
    for (int a = 0; a < nodes_per_cell_; ++a) {
      const double* g = node_values.data() + static_cast<std::size_t>(nodes[a]) * dim_;
      for (int k = 0; k < dim_; ++k) F[k] += w * N[a] * g[k];
    }
  }
}

void CouplingPoints::nodal_velocity(std::span<const double> point_velocity,
                                    std::span<double> node_velocity) {
  FSI_ASSERT(point_velocity.size() == static_cast<std::size_t>(num_points_) * dim_ &&
                 node_velocity.size() == static_cast<std::size_t>(num_nodes_) * dim_,
             "coupling points: " << point_velocity.size() << " point and " << node_velocity.size()
                                 << " node values");
  if (kind_ == CouplingPointKind::nodes) {
    std::copy(point_velocity.begin(), point_velocity.end(), node_velocity.begin());
    return;
  }
  gather(point_velocity, rhs_);
  mass_solver_.solve(rhs_, node_velocity);  // M v = b
}

void CouplingPoints::point_forces(std::span<const double> node_forces,
                                  std::span<double> point_forces) {
  FSI_ASSERT(node_forces.size() == static_cast<std::size_t>(num_nodes_) * dim_ &&
                 point_forces.size() == static_cast<std::size_t>(num_points_) * dim_,
             "coupling points: " << node_forces.size() << " node and " << point_forces.size()
                                 << " point values");
  if (kind_ == CouplingPointKind::nodes) {
    std::copy(node_forces.begin(), node_forces.end(), point_forces.begin());
    return;
  }
  std::copy(node_forces.begin(), node_forces.end(), rhs_.begin());
  mass_solver_.solve(rhs_, force_density_);  // G = M^-1 f
  scatter(force_density_, point_forces);
}

}  // namespace fsi::solid
