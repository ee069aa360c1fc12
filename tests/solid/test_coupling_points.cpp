// The coupling points of the immersed solid (solid/include/fsi/solid/coupling_points.hpp):
//  * nodes: the maps are the identity (Oks et al. 2022, eqs. 49-52);
//  * quadrature: a velocity field of the solid's own space is reproduced exactly by the L2
//    projection, also on curved cells; the force map is the exact transpose (equal power on both
//    sides) and conserves the total force; the points lie where the isoparametric map puts them.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "box_mesh.hpp"
#include "fsi/common/error.hpp"
#include "fsi/solid/coupling_points.hpp"

namespace fsi::solid {
namespace {

const LameParameters kLame = LameParameters::from_young_poisson(1.4e6, 0.4, "test");

fsi::common::Mesh test_mesh(int dim, bool curved) {
  fsi::common::Mesh mesh =
      dim == 2 ? testing::box_tri6(4, 3, 1.0, 0.6) : testing::box_tet10(2, 2, 2, 1.0, 0.8, 0.6);
  if (curved)
    testing::perturb_interior(mesh, 0.15);
  return mesh;
}

SolidModel test_model(const fsi::common::Mesh& mesh) {
  return SolidModel(mesh, Material(MaterialLaw::st_venant_kirchhoff, kLame), 1200.0,
                    BoundaryConditions{}, /*allow_floating=*/true);
}

std::vector<double> random_values(std::size_t n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> v(n);
  for (double& x : v) x = u(gen);
  return v;
}

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  return std::inner_product(a.begin(), a.end(), b.begin(), 0.0);
}

// A field of the P2 space on straight cells (quadratic), or of every isoparametric P2 space
// (affine), component k of point x.
double field(const double* x, int dim, int k, bool quadratic) {
  double v = 0.3 + 0.7 * k;
  for (int j = 0; j < dim; ++j) v += (0.2 * (j + 1) - 0.5 * k) * x[j];
  if (quadratic)
    v += 0.9 * x[0] * x[dim - 1] - 0.4 * (k + 1) * x[1] * x[1];
  return v;
}

void expect_field_reproduced(int dim, bool curved, bool quadratic) {
  const fsi::common::Mesh mesh = test_mesh(dim, curved);
  const SolidModel model = test_model(mesh);
  CouplingPoints points(model, CouplingPointKind::quadrature, 4);
  ASSERT_GT(points.num_points(), model.num_nodes());
  std::vector<double> x(static_cast<std::size_t>(points.num_points()) * dim);
  points.positions(mesh.x, x);
  std::vector<double> u(x.size());
  for (std::int64_t p = 0; p < points.num_points(); ++p) {
    for (int k = 0; k < dim; ++k) u[p * dim + k] = field(&x[p * dim], dim, k, quadratic);
  }
  std::vector<double> v(static_cast<std::size_t>(model.num_dofs()));
  points.nodal_velocity(u, v);
  double worst = 0.0;
  for (std::int32_t n = 0; n < model.num_nodes(); ++n) {
    for (int k = 0; k < dim; ++k) {
      worst = std::max(worst, std::abs(v[n * dim + k] - field(mesh.node(n), dim, k, quadratic)));
    }
  }
  // Exact but for round-off and the mass solve (values are O(1)).
  EXPECT_LT(worst, 1e-10) << dim << "D, curved " << curved << ", quadratic " << quadratic;
}

TEST(CouplingPoints, NodesAreTheIdentity) {
  const fsi::common::Mesh mesh = test_mesh(2, true);
  const SolidModel model = test_model(mesh);
  CouplingPoints points(model, CouplingPointKind::nodes);
  EXPECT_EQ(points.num_points(), model.num_nodes());
  const std::vector<double> a = random_values(model.num_dofs(), 1);
  std::vector<double> b(a.size());
  points.positions(a, b);
  EXPECT_EQ(a, b);
  points.nodal_velocity(a, b);
  EXPECT_EQ(a, b);
  points.point_forces(a, b);
  EXPECT_EQ(a, b);
}

TEST(CouplingPoints, ProjectionReproducesTheSolidsOwnVelocityFields) {
  for (const int dim : {2, 3}) {
    expect_field_reproduced(dim, /*curved=*/false, /*quadratic=*/true);
    expect_field_reproduced(dim, /*curved=*/true, /*quadratic=*/false);
  }
}

TEST(CouplingPoints, ProjectionDoesNotReproduceAKinkedField) {
  // The control of the test above: a field with a kink inside the cells (|x - 0.37|, as the
  // fluid's P1 velocity has at its cell edges) is not in the P2 space, and its projection differs
  // from its nodal values, so the exactness above is not an identity of the code.
  const fsi::common::Mesh mesh = test_mesh(2, false);
  const SolidModel model = test_model(mesh);
  CouplingPoints points(model, CouplingPointKind::quadrature, 4);
  std::vector<double> x(static_cast<std::size_t>(points.num_points()) * 2), u(x.size());
  points.positions(mesh.x, x);
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = std::abs(x[i - i % 2] - 0.37);
  std::vector<double> v(static_cast<std::size_t>(model.num_dofs()));
  points.nodal_velocity(u, v);
  double worst = 0.0;
  for (std::int32_t n = 0; n < model.num_nodes(); ++n) {
    worst = std::max(worst, std::abs(v[2 * n] - std::abs(mesh.node(n)[0] - 0.37)));
  }
  EXPECT_GT(worst, 1e-3);
}

TEST(CouplingPoints, ForcesAreTheExactTransposeAndConserveTheTotal) {
  for (const int dim : {2, 3}) {
    const fsi::common::Mesh mesh = test_mesh(dim, true);
    const SolidModel model = test_model(mesh);
    CouplingPoints points(model, CouplingPointKind::quadrature, 4);
    const std::size_t np = static_cast<std::size_t>(points.num_points()) * dim;
    const std::vector<double> f = random_values(model.num_dofs(), 2);
    const std::vector<double> u = random_values(np, 3);
    std::vector<double> F(np), v(model.num_dofs());
    points.point_forces(f, F);
    points.nodal_velocity(u, v);
    // Power: sum_q F_q . u_q = f . v (the energy identity of the spreading, eqs. 51-52).
    EXPECT_NEAR(dot(F, u), dot(f, v), 1e-11 * std::sqrt(dot(F, F) * dot(u, u)));
    for (int k = 0; k < dim; ++k) {
      double total_f = 0.0, total_F = 0.0;
      for (std::size_t i = k; i < f.size(); i += dim) total_f += f[i];
      for (std::size_t i = k; i < F.size(); i += dim) total_F += F[i];
      EXPECT_NEAR(total_F, total_f, 1e-11 * f.size()) << dim << "D, component " << k;
    }
  }
}

TEST(CouplingPoints, PointsFollowTheDeformedCells) {
  // A homogeneous deformation x = A X + c maps the points as it maps the nodes.
  const fsi::common::Mesh mesh = test_mesh(2, true);
  const SolidModel model = test_model(mesh);
  CouplingPoints points(model, CouplingPointKind::quadrature, 4);
  std::vector<double> X(static_cast<std::size_t>(points.num_points()) * 2), x(X.size());
  points.positions(mesh.x, X);
  std::vector<double> moved(mesh.x.size());
  const double A[2][2] = {{1.1, 0.3}, {-0.2, 0.9}};
  auto map = [&](const double* p, double* out) {
    for (int i = 0; i < 2; ++i) out[i] = A[i][0] * p[0] + A[i][1] * p[1] + 0.5 * (i + 1);
  };
  for (std::int32_t n = 0; n < model.num_nodes(); ++n) map(mesh.node(n), &moved[2 * n]);
  points.positions(moved, x);
  for (std::int64_t p = 0; p < points.num_points(); ++p) {
    double expected[2];
    map(&X[2 * p], expected);
    EXPECT_NEAR(x[2 * p], expected[0], 1e-14);
    EXPECT_NEAR(x[2 * p + 1], expected[1], 1e-14);
  }
}

TEST(CouplingPoints, RefusesAnUntabulatedDegree) {
  const SolidModel model = test_model(test_mesh(3, false));
  try {
    CouplingPoints points(model, CouplingPointKind::quadrature, 9);
    FAIL() << "degree 9 accepted";
  } catch (const fsi::common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("coupling.quadrature_degree"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(parse_coupling_point_kind("gauss", "coupling.points"), fsi::common::Error);
}

}  // namespace
}  // namespace fsi::solid
