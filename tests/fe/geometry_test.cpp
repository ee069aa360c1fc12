// Straight-simplex geometry: barycentric coordinates, point-in-simplex, volumes and sizes.
#include "fsi/common/geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using namespace fsi::common;

constexpr double eps = std::numeric_limits<double>::epsilon();

SimplexVertices<2> reference_triangle() {
  SimplexVertices<2> V;
  V << 0, 1, 0, 0, 0, 1;
  return V;
}
SimplexVertices<3> reference_tetrahedron() {
  SimplexVertices<3> V;
  V << 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1;
  return V;
}
SimplexVertices<3> skewed_tetrahedron() {
  SimplexVertices<3> V;
  V << 0.1, 2.0, 0.3, 0.2,  // x
      -0.2, 0.1, 1.5, 0.3,  // y
      0.0, 0.2, -0.1, 0.9;  // z
  return V;
}

TEST(SimplexGeometry, VolumesAndOrientation) {
  EXPECT_DOUBLE_EQ(signed_simplex_volume<2>(reference_triangle()), 0.5);
  EXPECT_DOUBLE_EQ(signed_simplex_volume<3>(reference_tetrahedron()), 1.0 / 6);
  SimplexVertices<3> swapped = reference_tetrahedron();
  swapped.col(1).swap(swapped.col(2));
  EXPECT_DOUBLE_EQ(signed_simplex_volume<3>(swapped), -1.0 / 6);
  EXPECT_DOUBLE_EQ(simplex_volume<3>(swapped), 1.0 / 6);
}

TEST(SimplexGeometry, SizeMeasures) {
  EXPECT_DOUBLE_EQ(simplex_diameter<2>(reference_triangle()), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(simplex_min_edge_length<3>(reference_tetrahedron()), 1.0);
  // Equilateral triangle of side 1: r = 1/(2 sqrt 3); regular tetrahedron of side s: r = s/sqrt 24.
  SimplexVertices<2> eq;
  eq << 0, 1, 0.5, 0, 0, std::sqrt(3.0) / 2;
  EXPECT_NEAR(simplex_inradius<2>(eq), 1 / (2 * std::sqrt(3.0)), 4 * eps);
  SimplexVertices<3> reg;
  reg << 1, 1, -1, -1, 1, -1, 1, -1, 1, -1, -1, 1;  // side 2 sqrt 2
  EXPECT_NEAR(simplex_inradius<3>(reg), 2 * std::sqrt(2.0) / std::sqrt(24.0), 4 * eps);
  EXPECT_NEAR(simplex_centroid<3>(reg).norm(), 0.0, eps);
}

TEST(SimplexGeometry, BarycentricCoordinatesOfVerticesAndCentroid) {
  const SimplexVertices<3> V = skewed_tetrahedron();
  const AffineSimplexMap<3> map(V);
  for (int i = 0; i < 4; ++i) {
    const Barycentric<3> l = map.barycentric(V.col(i));
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(l[j], i == j ? 1.0 : 0.0, 16 * eps);
  }
  const Barycentric<3> c = barycentric_coordinates<3>(V, simplex_centroid<3>(V));
  for (int j = 0; j < 4; ++j) EXPECT_NEAR(c[j], 0.25, 16 * eps);
  // p = sum l_i v_i for an arbitrary point.
  const Eigen::Vector3d p(0.4, 0.3, 0.2);
  EXPECT_LE((V * map.barycentric(p) - p).norm(), 16 * eps);
}

TEST(SimplexGeometry, PointInSimplexWithTolerance) {
  const SimplexVertices<2> V = reference_triangle();
  EXPECT_TRUE(point_in_simplex<2>(V, Eigen::Vector2d(0.2, 0.2), 0.0));
  EXPECT_FALSE(point_in_simplex<2>(V, Eigen::Vector2d(0.6, 0.6), 0.0));
  EXPECT_FALSE(point_in_simplex<2>(V, Eigen::Vector2d(-0.1, 0.5), 0.0));
  // Just outside facet x = 0: refused without tolerance, accepted with one larger than the gap.
  const Eigen::Vector2d near(-1e-10, 0.5);
  EXPECT_FALSE(point_in_simplex<2>(V, near, 0.0));
  EXPECT_TRUE(point_in_simplex<2>(V, near, 1e-9));
  // On a vertex and on the hypotenuse.
  EXPECT_TRUE(point_in_simplex<2>(V, Eigen::Vector2d(1.0, 0.0), 0.0));
  EXPECT_TRUE(point_in_simplex<2>(V, Eigen::Vector2d(0.5, 0.5), 4 * eps));
  EXPECT_TRUE(
      point_in_simplex<3>(skewed_tetrahedron(), simplex_centroid<3>(skewed_tetrahedron()), 0.0));
}

TEST(SimplexGeometry, DegenerateSimplexContainsNothing) {
  SimplexVertices<2> flat;
  flat << 0, 1, 2, 0, 0, 0;
  EXPECT_EQ(signed_simplex_volume<2>(flat), 0.0);
  EXPECT_FALSE(point_in_simplex<2>(flat, Eigen::Vector2d(0.5, 0.0), 1e-6));
}

TEST(SimplexGeometry, JacobianColumnsAreEdgesFromVertexZero) {
  const SimplexVertices<3> V = skewed_tetrahedron();
  const Eigen::Matrix3d J = simplex_jacobian<3>(V);
  for (int k = 0; k < 3; ++k) EXPECT_EQ((J.col(k) - (V.col(k + 1) - V.col(0))).norm(), 0.0);
  const AffineSimplexMap<3> map(V);
  EXPECT_NEAR(map.det_jacobian(), 6 * signed_simplex_volume<3>(V), 16 * eps);
  EXPECT_LE((map.reference_coordinates(V.col(2)) - Eigen::Vector3d(0, 1, 0)).norm(), 16 * eps);
}

}  // namespace
