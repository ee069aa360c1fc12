// Lagrange P1/P2 bases on the reference simplices and the isoparametric map.
#include "fsi/common/basis.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>

namespace {

using namespace fsi::common;

constexpr double eps = std::numeric_limits<double>::epsilon();

// Random points strictly inside the reference simplex (fixed seed: reproducible).
template <class Basis>
std::vector<typename Basis::Point> interior_points(int count) {
  std::mt19937 gen(12345);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<typename Basis::Point> pts;
  while (static_cast<int>(pts.size()) < count) {
    typename Basis::Point p;
    for (int k = 0; k < Basis::dim; ++k) p[k] = u(gen);
    if (p.sum() < 1.0)
      pts.push_back(p);
  }
  return pts;
}

template <class Basis>
class LagrangeBasisTest : public ::testing::Test {};
using Bases = ::testing::Types<P1Triangle, P2Triangle, P1Tetrahedron, P2Tetrahedron>;
TYPED_TEST_SUITE(LagrangeBasisTest, Bases);

TYPED_TEST(LagrangeBasisTest, NodeCount) {
  constexpr int expected[2][2] = {{3, 6}, {4, 10}};
  EXPECT_EQ(TypeParam::num_nodes, expected[TypeParam::dim - 2][TypeParam::degree - 1]);
}

TYPED_TEST(LagrangeBasisTest, PartitionOfUnityAndZeroGradientSum) {
  for (const auto& xi : interior_points<TypeParam>(50)) {
    EXPECT_NEAR(TypeParam::values(xi).sum(), 1.0, 16 * eps);
    const auto g = TypeParam::reference_gradients(xi);
    EXPECT_LE(g.colwise().sum().cwiseAbs().maxCoeff(), 64 * eps);
  }
}

TYPED_TEST(LagrangeBasisTest, KroneckerPropertyAtNodes) {
  for (int a = 0; a < TypeParam::num_nodes; ++a) {
    const auto n = TypeParam::values(TypeParam::node(a));
    for (int b = 0; b < TypeParam::num_nodes; ++b) {
      EXPECT_NEAR(n[b], a == b ? 1.0 : 0.0, 4 * eps) << "N_" << b << " at node " << a;
    }
  }
}

TYPED_TEST(LagrangeBasisTest, GradientsMatchCentralDifferences) {
  const double h = 1e-5;
  for (const auto& xi : interior_points<TypeParam>(20)) {
    const auto g = TypeParam::reference_gradients(xi);
    for (int k = 0; k < TypeParam::dim; ++k) {
      typename TypeParam::Point d = TypeParam::Point::Zero();
      d[k] = h;
      const auto fd = ((TypeParam::values(xi + d) - TypeParam::values(xi - d)) / (2 * h)).eval();
      // Central differences of quadratics are exact; what remains is round-off eps/h ~ 1e-11.
      EXPECT_LE((g.col(k) - fd).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
}

TYPED_TEST(LagrangeBasisTest, ReproducesPolynomialsOfItsDegree) {
  // p(xi) = 1 + 2 xi_0 - 3 xi_1 (+ xi_0 xi_1 - 2 xi_1^2 for P2), interpolated from its nodal
  // values.
  auto p = [](const typename TypeParam::Point& xi) {
    double v = 1 + 2 * xi[0] - 3 * xi[1] + (TypeParam::dim == 3 ? 0.5 * xi[2] : 0.0);
    if (TypeParam::degree == 2)
      v += xi[0] * xi[1] - 2 * xi[1] * xi[1];
    return v;
  };
  typename TypeParam::Values nodal;
  for (int a = 0; a < TypeParam::num_nodes; ++a) nodal[a] = p(TypeParam::node(a));
  for (const auto& xi : interior_points<TypeParam>(30)) {
    EXPECT_NEAR(nodal.dot(TypeParam::values(xi)), p(xi), 32 * eps);
  }
}

// A P1 simplex with random vertices, positively oriented, and its straight P2 counterpart.
template <int Dim>
typename LagrangeBasis<Dim, 1>::NodeCoordinates random_simplex() {
  typename LagrangeBasis<Dim, 1>::NodeCoordinates V;
  V.setZero();
  V.template rightCols<Dim>().setIdentity();
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  for (int i = 0; i < V.size(); ++i) V(i) += u(gen);
  return V;
}

template <int Dim>
typename LagrangeBasis<Dim, 2>::NodeCoordinates straight_p2(
    const typename LagrangeBasis<Dim, 1>::NodeCoordinates& V) {
  typename LagrangeBasis<Dim, 2>::NodeCoordinates X;
  X.template leftCols<Dim + 1>() = V;
  for (int e = 0; e < P2Edges<Dim>::count; ++e) {
    const auto& ij = P2Edges<Dim>::vertices[e];
    X.col(Dim + 1 + e) = 0.5 * (V.col(ij[0]) + V.col(ij[1]));
  }
  return X;
}

template <int Dim>
void expect_straight_p2_map_equals_p1_map() {
  using B1 = LagrangeBasis<Dim, 1>;
  using B2 = LagrangeBasis<Dim, 2>;
  const auto V = random_simplex<Dim>();
  const auto X = straight_p2<Dim>(V);
  for (const auto& xi : interior_points<B2>(30)) {
    const auto m1 = IsoparametricMap<B1>::evaluate(V, xi);
    const auto m2 = IsoparametricMap<B2>::evaluate(X, xi);
    EXPECT_LE((IsoparametricMap<B1>::map(V, xi) - IsoparametricMap<B2>::map(X, xi)).norm(),
              16 * eps);
    EXPECT_LE((m1.jacobian - m2.jacobian).cwiseAbs().maxCoeff(), 32 * eps);
    EXPECT_NEAR(m1.det_jacobian, m2.det_jacobian, 32 * eps);
    EXPECT_GT(m1.det_jacobian, 0.0);
    EXPECT_LE((m1.inverse_jacobian * m1.jacobian - decltype(m1.jacobian)::Identity())
                  .cwiseAbs()
                  .maxCoeff(),
              32 * eps);
  }
}

TEST(IsoparametricMap, StraightP2TriangleEqualsP1Map) {
  expect_straight_p2_map_equals_p1_map<2>();
}
TEST(IsoparametricMap, StraightP2TetrahedronEqualsP1Map) {
  expect_straight_p2_map_equals_p1_map<3>();
}

// Isoparametric P2 elements reproduce linear fields exactly even on curved cells, because x itself
// is in the span: the physical gradient of u = c.x + d must be c everywhere.
template <int Dim>
void expect_linear_field_gradient_on_curved_cell() {
  using B2 = LagrangeBasis<Dim, 2>;
  auto X = straight_p2<Dim>(random_simplex<Dim>());
  X.col(Dim + 1) += Eigen::Matrix<double, Dim, 1>::Constant(0.08);  // bend edge e01
  Eigen::Matrix<double, Dim, 1> c;
  for (int k = 0; k < Dim; ++k) c[k] = 0.7 - 1.3 * k;
  typename B2::Values u;
  for (int a = 0; a < B2::num_nodes; ++a) u[a] = c.dot(X.col(a)) + 0.25;
  for (const auto& xi : interior_points<B2>(30)) {
    const auto dN = B2::reference_gradients(xi);
    const auto map = IsoparametricMap<B2>::evaluate(X, dN);
    ASSERT_GT(map.det_jacobian, 0.0);
    const Eigen::Matrix<double, 1, Dim> grad = u.transpose() * map.physical_gradients(dN);
    EXPECT_LE((grad.transpose() - c).cwiseAbs().maxCoeff(), 1e-13);  // ~100 flops, O(1) values
  }
}

TEST(IsoparametricMap, CurvedP2TriangleReproducesLinearField) {
  expect_linear_field_gradient_on_curved_cell<2>();
}
TEST(IsoparametricMap, CurvedP2TetrahedronReproducesLinearField) {
  expect_linear_field_gradient_on_curved_cell<3>();
}

TEST(BasisTabulation, IntegralsOfShapeFunctionsOnReferenceSimplex) {
  // Known closed forms: P1 int N_a = |K|/(d+1); P2 triangle vertex 0, edge |K|/3;
  // P2 tetrahedron vertex -|K|/20, edge |K|/5. Degree-2 rules integrate them exactly.
  auto integrals = [](const auto& tab) {
    auto sum = tab.values[0];
    sum.setZero();
    for (int q = 0; q < tab.num_points(); ++q) sum += tab.weights[q] * tab.values[q];
    return sum;
  };
  const auto t1 = integrals(BasisTabulation<P1Triangle>(simplex_quadrature(2, 1)));
  const auto t2 = integrals(BasisTabulation<P2Triangle>(simplex_quadrature(2, 2)));
  const auto k1 = integrals(BasisTabulation<P1Tetrahedron>(simplex_quadrature(3, 1)));
  const auto k2 = integrals(BasisTabulation<P2Tetrahedron>(simplex_quadrature(3, 2)));
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(t1[a], 0.5 / 3, 4 * eps);
  for (int a = 0; a < 6; ++a) EXPECT_NEAR(t2[a], a < 3 ? 0.0 : 0.5 / 3, 4 * eps);
  for (int a = 0; a < 4; ++a) EXPECT_NEAR(k1[a], 1.0 / 24, 4 * eps);
  for (int a = 0; a < 10; ++a) EXPECT_NEAR(k2[a], a < 4 ? -1.0 / 120 : 1.0 / 30, 4 * eps);
}

TEST(GatherCellCoordinates, PicksNodesByIndex) {
  const std::vector<double> x = {0, 0, 5, 5, 1, 0, 0, 1};
  const std::int32_t cell[] = {0, 2, 3};
  const auto X = gather_cell_coordinates<P1Triangle>(x.data(), cell);
  EXPECT_EQ(X(0, 1), 1.0);
  EXPECT_EQ(X(1, 2), 1.0);
  EXPECT_EQ(X(0, 0), 0.0);
}

}  // namespace
