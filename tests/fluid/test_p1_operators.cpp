// Exact identities of the P1 kernels (Oks et al. 2022, eqs. 7, 11–16, 24) on structured and
// perturbed meshes. Each identity holds in exact arithmetic; the tolerances are a small multiple of
// the rounding of sums over ~10^3 terms of O(1) numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fluid_test_meshes.hpp"
#include "fsi/common/error.hpp"
#include "fsi/fluid/fluid_config.hpp"
#include "fsi/fluid/p1_operators.hpp"

namespace fsi::fluid {
namespace {

constexpr double kTol = 1e-12;

// Move interior nodes randomly (by up to 20 % of h) so that no identity relies on symmetry.
common::Mesh perturbed(common::Mesh m, double h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> shift(-0.2 * h, 0.2 * h);
  for (std::int32_t a = 0; a < m.num_nodes(); ++a) {
    bool boundary = false;
    for (int k = 0; k < m.dim; ++k) {
      const double x = m.x[m.dim * a + k];
      boundary = boundary || x < 1e-12 || x > 1 - 1e-12;
    }
    if (!boundary) {
      for (int k = 0; k < m.dim; ++k) m.x[m.dim * a + k] += shift(rng);
    }
  }
  return m;
}

std::vector<common::Mesh> meshes() {
  return {perturbed(testing::rectangle_mesh(12, 9), 1.0 / 12, 1),
          perturbed(testing::box_mesh(5, 4, 3), 1.0 / 5, 2)};
}

std::vector<double> random_field(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> value(-1, 1);
  std::vector<double> v(n);
  for (double& x : v) x = value(rng);
  return v;
}

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

bool on_boundary(const common::Mesh& m, std::int32_t a) {
  for (int k = 0; k < m.dim; ++k) {
    const double x = m.x[m.dim * a + k];
    if (x < 1e-12 || x > 1 - 1e-12)
      return true;
  }
  return false;
}

TEST(P1Operators, LumpedMassSumsToTheVolume) {
  for (const auto& m : meshes()) {
    const P1Operators ops(m, m.num_cells());
    std::vector<double> mass(m.num_nodes(), 0.0);
    ops.add_lumped_mass(mass);
    double total = 0;
    for (double v : mass) total += v;
    EXPECT_NEAR(total, 1.0, kTol) << m.source;
  }
}

TEST(P1Operators, DivergenceIsMinusTheTransposedGradient) {
  // D = -G^T (eqs. 15, 16): phi . (D u) = -u . (G phi) for any u, phi.
  for (const auto& m : meshes()) {
    const P1Operators ops(m, m.num_cells());
    const auto n = static_cast<std::size_t>(m.num_nodes());
    const auto u = random_field(n * m.dim, 3), phi = random_field(n, 4);
    std::vector<double> du(n, 0.0), gphi(n * m.dim, 0.0);
    ops.add_divergence(u, du);
    ops.add_gradient(phi, gphi);
    EXPECT_NEAR(dot(phi, du), -dot(u, gphi), kTol) << m.source;
  }
}

TEST(P1Operators, GradientOfALinearFieldAtInteriorNodes) {
  // (G phi)_a = -(phi, dN_a/dx) = (grad phi, N_a) = M_a grad phi for linear phi, interior a.
  for (const auto& m : meshes()) {
    const P1Operators ops(m, m.num_cells());
    const auto n = static_cast<std::size_t>(m.num_nodes());
    const double g[3] = {0.3, -1.7, 0.9};
    std::vector<double> phi(n), gphi(n * m.dim, 0.0), mass(n, 0.0);
    for (std::size_t a = 0; a < n; ++a) {
      phi[a] = 2.0;
      for (int k = 0; k < m.dim; ++k) phi[a] += g[k] * m.x[m.dim * a + k];
    }
    ops.add_gradient(phi, gphi);
    ops.add_lumped_mass(mass);
    for (std::int32_t a = 0; a < m.num_nodes(); ++a) {
      if (on_boundary(m, a))
        continue;
      for (int k = 0; k < m.dim; ++k) EXPECT_NEAR(gphi[m.dim * a + k], mass[a] * g[k], kTol);
    }
  }
}

TEST(P1Operators, LaplacianMatrixIsSymmetricWithZeroRowSumsAndMatchesTheKernel) {
  for (const auto& m : meshes()) {
    const P1Operators ops(m, m.num_cells());
    const LocalCsr k = ops.laplacian_matrix();
    const auto n = static_cast<std::size_t>(m.num_nodes());
    const auto phi = random_field(n, 5);
    std::vector<double> by_matrix(n, 0.0), by_kernel(n, 0.0);
    ops.add_laplacian(phi, by_kernel);
    auto entry = [&](std::int32_t i, std::int32_t j) {
      for (std::int32_t p = k.offsets[i]; p < k.offsets[i + 1]; ++p) {
        if (k.columns[p] == j)
          return k.values[p];
      }
      return 0.0;
    };
    for (std::int32_t i = 0; i < m.num_nodes(); ++i) {
      double row = 0;
      for (std::int32_t p = k.offsets[i]; p < k.offsets[i + 1]; ++p) {
        row += k.values[p];
        by_matrix[i] += k.values[p] * phi[k.columns[p]];
        EXPECT_NEAR(k.values[p], entry(k.columns[p], i), kTol);
        if (p > k.offsets[i]) {
          EXPECT_LT(k.columns[p - 1], k.columns[p]);  // sorted, unique
        }
      }
      EXPECT_NEAR(row, 0.0, kTol);
      EXPECT_NEAR(by_matrix[i], by_kernel[i], kTol);
    }
    // Positive semi-definite, and phi . K phi = int |grad phi_h|^2 > 0 for non-constant phi.
    EXPECT_GT(dot(phi, by_kernel), 0.0);
  }
}

TEST(P1Operators, EmacConvectionConservesKineticEnergy) {
  // For u_h = 0 on the boundary: (2 eps(u)u + (div u)u, u) = 0 exactly (EMAC, eq. 7), so with
  // nu = 0 the only work is the interpolated kinetic-energy gradient's:
  //   u . B = (grad I_h k, u_h) = -(I_h k, div u_h) = -sum_a k_a (D u)_a,  k_a = |u_a|^2 / 2.
  for (const auto& m : meshes()) {
    const P1Operators ops(m, m.num_cells());
    const auto n = static_cast<std::size_t>(m.num_nodes());
    auto u = random_field(n * m.dim, 6);
    for (std::int32_t a = 0; a < m.num_nodes(); ++a) {
      if (!on_boundary(m, a))
        continue;
      for (int k = 0; k < m.dim; ++k) u[m.dim * a + k] = 0.0;
    }
    std::vector<double> b(n * m.dim, 0.0), du(n, 0.0), kinetic(n, 0.0);
    ops.add_momentum_rhs(u, 0.0, ViscousForm::laplacian, b);
    ops.add_divergence(u, du);
    for (std::size_t a = 0; a < n; ++a) {
      for (int k = 0; k < m.dim; ++k) kinetic[a] += 0.5 * u[m.dim * a + k] * u[m.dim * a + k];
    }
    EXPECT_NEAR(dot(u, b), -dot(kinetic, du), kTol) << m.source;
    EXPECT_GT(std::abs(dot(kinetic, du)), 1e-3);  // the identity is not trivially 0 = 0
  }
}

TEST(P1Operators, EmacConvectionConservesMomentumAwayFromBoundaries) {
  // sum_a (C(u), N_a) = int C(u) = int div(u (x) u) - grad I_h k = boundary terms only: zero for
  // u_h = 0 on the boundary (k_h too).
  for (const auto& m : meshes()) {
    const P1Operators ops(m, m.num_cells());
    const auto n = static_cast<std::size_t>(m.num_nodes());
    auto u = random_field(n * m.dim, 7);
    for (std::int32_t a = 0; a < m.num_nodes(); ++a) {
      if (!on_boundary(m, a))
        continue;
      for (int k = 0; k < m.dim; ++k) u[m.dim * a + k] = 0.0;
    }
    std::vector<double> b(n * m.dim, 0.0);
    ops.add_momentum_rhs(u, 0.0, ViscousForm::laplacian, b);
    for (int k = 0; k < m.dim; ++k) {
      double total = 0;
      for (std::size_t a = 0; a < n; ++a) total += b[m.dim * a + k];
      EXPECT_NEAR(total, 0.0, kTol) << m.source << " component " << k;
    }
  }
}

TEST(P1Operators, ViscousWorkIsTheDissipation) {
  // The viscous part (difference of nu > 0 and nu = 0): u . B_visc = -nu (grad u, grad u)
  // = -nu sum_i u_i . K_p u_i in the Laplacian form.
  for (const auto& m : meshes()) {
    const P1Operators ops(m, m.num_cells());
    const auto n = static_cast<std::size_t>(m.num_nodes());
    const auto u = random_field(n * m.dim, 8);
    std::vector<double> with_nu(n * m.dim, 0.0), without(n * m.dim, 0.0);
    const double nu = 0.37;
    ops.add_momentum_rhs(u, nu, ViscousForm::laplacian, with_nu);
    ops.add_momentum_rhs(u, 0.0, ViscousForm::laplacian, without);
    double work = 0;
    for (std::size_t q = 0; q < with_nu.size(); ++q) work += u[q] * (with_nu[q] - without[q]);
    double dissipation = 0;
    for (int k = 0; k < m.dim; ++k) {
      std::vector<double> uk(n), kuk(n, 0.0);
      for (std::size_t a = 0; a < n; ++a) uk[a] = u[m.dim * a + k];
      ops.add_laplacian(uk, kuk);
      dissipation += nu * dot(uk, kuk);
    }
    EXPECT_NEAR(work, -dissipation, kTol * dissipation) << m.source;
  }
}

TEST(P1Operators, SymmetricViscousFormVanishesForARigidRotation) {
  // For a rigid rotation u = (-y, x), eps(u) = 0 on every cell: the symmetric viscous form adds
  // nothing at any node (the Laplacian form would: grad u != 0 gives boundary-node fluxes).
  const common::Mesh m = testing::rectangle_mesh(6, 6);
  const P1Operators ops(m, m.num_cells());
  const auto n = static_cast<std::size_t>(m.num_nodes());
  std::vector<double> u(2 * n);
  for (std::size_t a = 0; a < n; ++a) {
    u[2 * a] = -m.x[2 * a + 1];
    u[2 * a + 1] = m.x[2 * a];
  }
  std::vector<double> sym(2 * n, 0.0), conv(2 * n, 0.0);
  ops.add_momentum_rhs(u, 1.0, ViscousForm::symmetric, sym);
  ops.add_momentum_rhs(u, 0.0, ViscousForm::symmetric, conv);
  for (std::size_t q = 0; q < sym.size(); ++q) EXPECT_NEAR(sym[q], conv[q], kTol);
}

TEST(P1Operators, RefusesNonP1AndDegenerateCells) {
  common::Mesh m = testing::rectangle_mesh(2, 2);
  m.x[2 * 4] = m.x[2 * 0];  // node 4 (centre) onto node 0: cells around it collapse
  m.x[2 * 4 + 1] = m.x[2 * 0 + 1];
  EXPECT_THROW(P1Operators(m, m.num_cells()), common::Error);
  common::Mesh p2 = testing::rectangle_mesh(2, 2);
  p2.cell_type = common::CellType::tri6;
  EXPECT_THROW(P1Operators(p2, 0), common::Error);
}

}  // namespace
}  // namespace fsi::fluid
