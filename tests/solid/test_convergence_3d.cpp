// Observed order of convergence of the 3D solid (tet10, St Venant-Kirchhoff) against a
// manufactured large-deformation solution: a smooth displacement u(X) on the unit cube, the body
// force b = -Div P(I + grad u) that makes it an exact static solution (Oks et al. 2022, eq. 37
// without inertia), u itself as Dirichlet data on the whole boundary. Quadratic elements: the L2
// error of the displacement is O(h^3) (the homogeneous cases are exact: test_homogeneous.cpp).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "box_mesh.hpp"
#include "fsi/common/basis.hpp"
#include "fsi/common/quadrature.hpp"
#include "fsi/solid/solid_model.hpp"

namespace fsi::solid {
namespace {

using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;
using Tet10 = fsi::common::P2Tetrahedron;

const LameParameters kLame = LameParameters::from_young_poisson(1.4e6, 0.4, "test");
const Material kMaterial(MaterialLaw::st_venant_kirchhoff, kLame);

// The manufactured displacement: a bend, a twist and a stretch, strains up to about 0.1.
Vector3 exact_displacement(const Vector3& X) {
  const double pi = std::numbers::pi;
  return 0.04 * Vector3(std::sin(pi * X[1]) * std::cos(0.5 * pi * X[2]) + X[0] * X[0],
                        std::sin(pi * X[2]) * X[0] - X[1] * X[2],
                        std::cos(pi * X[0]) * X[1] + std::sin(0.5 * pi * X[2]));
}

// grad u by central differences (step 1e-5: truncation 1e-10 relative, far below the
// discretisation error of 1e-5 at the finest level).
Matrix3 exact_gradient(const Vector3& X) {
  constexpr double step = 1e-5;
  Matrix3 G;
  for (int J = 0; J < 3; ++J) {
    Vector3 e = Vector3::Zero();
    e[J] = step;
    G.col(J) = (exact_displacement(X + e) - exact_displacement(X - e)) / (2 * step);
  }
  return G;
}

Matrix3 nominal_stress(const Vector3& X) {  // P = F S, traction t_i = P_iJ N_J
  const Matrix3 F = Matrix3::Identity() + exact_gradient(X);
  MaterialResponse<3> response;
  kMaterial.evaluate<3>(F, false, response);
  return F * response.S;
}

// b = -Div P by central differences of P (step 1e-3 on a field of unit length scale: truncation
// error 1e-7 relative, the 1e-5 of the inner differences amplified to 1e-8; both far below the
// discretisation error, which is what the observed orders measure).
Vector3 body_force(const Vector3& X) {
  constexpr double step = 1e-3;
  Vector3 div = Vector3::Zero();
  for (int J = 0; J < 3; ++J) {
    Vector3 e = Vector3::Zero();
    e[J] = step;
    div += (nominal_stress(X + e) - nominal_stress(X - e)).col(J) / (2 * step);
  }
  return -div;
}

struct LevelResult {
  double l2_error = 0;     // relative: ||u_h - u|| / ||u||
  double nodal_error = 0;  // max over nodes |u_h - u| / max |u|
};

LevelResult solve_level(int n) {
  const fsi::common::Mesh mesh = testing::box_tet10(n, n, n, 1.0, 1.0, 1.0);
  BoundaryConditions bc;
  for (const char* tag : {"left", "right", "bottom", "top", "back", "front"}) {
    bc.dirichlet.push_back({tag, {true, true, true}, {0, 0, 0}, "test"});
  }
  const SolidModel model(mesh, kMaterial, 1000.0, bc);
  const auto& rule = fsi::common::simplex_quadrature(3, 5);  // the body force is not polynomial

  // Load vector f^A = int W^A b dV0; the boundary values of u into the prescribed unknowns.
  std::vector<double> load(model.num_dofs(), 0.0), d(model.num_dofs(), 0.0);
  for (std::int32_t c = 0; c < mesh.num_cells(); ++c) {
    const auto X = fsi::common::gather_cell_coordinates<Tet10>(mesh.x.data(), mesh.cell(c));
    for (int q = 0; q < rule.num_points(); ++q) {
      const Vector3 xi = Eigen::Map<const Vector3>(rule.point(q));
      const auto map = fsi::common::IsoparametricMap<Tet10>::evaluate(X, xi);
      const Vector3 b = body_force(fsi::common::IsoparametricMap<Tet10>::map(X, xi));
      const auto N = Tet10::values(xi);
      for (int a = 0; a < Tet10::num_nodes; ++a) {
        for (int i = 0; i < 3; ++i) {
          load[3 * mesh.cell(c)[a] + i] += rule.weights[q] * map.det_jacobian * N[a] * b[i];
        }
      }
    }
  }
  // Start Newton from the interpolant of u (its prescribed values are the boundary data): from
  // d = 0 with the boundary values in place, the cells along the boundary of the finer meshes
  // start inverted. Newton converges to the discrete solution from either start.
  for (std::int32_t node = 0; node < model.num_nodes(); ++node) {
    const Vector3 u = exact_displacement(Eigen::Map<const Vector3>(&mesh.x[3 * node]));
    for (int i = 0; i < 3; ++i) d[3 * node + i] = u[i];
  }
  double load_norm = 0;
  for (std::int32_t k = 0; k < model.num_dofs(); ++k) {
    if (!model.prescribed()[k])
      load_norm += load[k] * load[k];
  }
  load_norm = std::sqrt(load_norm);

  // Newton on f_int(d) - f = 0 (residual() at load factor 0 gives f_int and the tangent, zero
  // and identity on the prescribed unknowns, which keep their values), to 1e-11 of |f|: the
  // rounding of the sums is ~1e-15 of it, the remaining Newton error far below the 1e-5 to 1e-2
  // discretisation error.
  SparseMatrix K = model.make_matrix();
  LinearSolver solver(LinearSolverKind::cholmod);
  std::vector<double> r(model.num_dofs()), delta(model.num_dofs());
  double norm = 0;
  for (int it = 0; it < 20; ++it) {
    model.residual(d, 0.0, r, &K);
    norm = 0;
    for (std::int32_t k = 0; k < model.num_dofs(); ++k) {
      if (!model.prescribed()[k])
        r[k] -= load[k];
      norm += r[k] * r[k];
    }
    norm = std::sqrt(norm);
    if (norm <= 1e-11 * load_norm)
      break;
    solver.factor(K);
    solver.solve(r, delta);
    for (std::int32_t k = 0; k < model.num_dofs(); ++k) d[k] -= delta[k];
  }
  EXPECT_LE(norm, 1e-11 * load_norm) << "Newton did not converge at n = " << n;

  LevelResult result;
  double error2 = 0, exact2 = 0, largest = 0;
  for (std::int32_t c = 0; c < mesh.num_cells(); ++c) {
    const auto X = fsi::common::gather_cell_coordinates<Tet10>(mesh.x.data(), mesh.cell(c));
    Eigen::Matrix<double, 3, Tet10::num_nodes> U;
    for (int a = 0; a < Tet10::num_nodes; ++a) {
      for (int i = 0; i < 3; ++i) U(i, a) = d[3 * mesh.cell(c)[a] + i];
    }
    for (int q = 0; q < rule.num_points(); ++q) {
      const Vector3 xi = Eigen::Map<const Vector3>(rule.point(q));
      const double w =
          rule.weights[q] * fsi::common::IsoparametricMap<Tet10>::evaluate(X, xi).det_jacobian;
      const Vector3 u = exact_displacement(fsi::common::IsoparametricMap<Tet10>::map(X, xi));
      error2 += w * (U * Tet10::values(xi) - u).squaredNorm();
      exact2 += w * u.squaredNorm();
    }
  }
  for (std::int32_t node = 0; node < model.num_nodes(); ++node) {
    const Vector3 u = exact_displacement(Eigen::Map<const Vector3>(&mesh.x[3 * node]));
    largest = std::max(largest, u.norm());
    result.nodal_error =
        std::max(result.nodal_error, (Eigen::Map<const Vector3>(&d[3 * node]) - u).norm());
  }
  result.l2_error = std::sqrt(error2 / exact2);
  result.nodal_error /= largest;
  return result;
}

TEST(SolidConvergence3D, Tet10DisplacementIsThirdOrderInL2) {
  const int levels[] = {2, 4, 8};
  std::vector<LevelResult> results;
  for (int n : levels) {
    results.push_back(solve_level(n));
    std::printf("tet10 StVK manufactured, h = 1/%d: displacement L2 error %.4e, nodal %.4e\n", n,
                results.back().l2_error, results.back().nodal_error);
  }
  for (std::size_t k = 1; k < results.size(); ++k) {
    const double order = std::log2(results[k - 1].l2_error / results[k].l2_error);
    std::printf("tet10 h = 1/%d -> 1/%d: observed L2 order %.3f\n", levels[k - 1], levels[k],
                order);
    // P2: order 3 (measured 2.96 for 1/2 -> 1/4 and 2.98 for 1/4 -> 1/8, 2026-12-19); 2.7 leaves
    // room for the coarse first step, 3.5 holds it to third order (a higher order would mean the
    // measure misses the error of the P2 space).
    EXPECT_GT(order, 2.7);
    EXPECT_LT(order, 3.5);
  }
}

}  // namespace
}  // namespace fsi::solid
