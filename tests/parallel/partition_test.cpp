// Dual graph and METIS partition (serial functions; every rank runs them).
#include "fsi/common/partition.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "fsi/common/error.hpp"
#include "test_meshes.hpp"

namespace fsi::test {
namespace {

using common::Adjacency;
using common::dual_graph;
using common::partition_cells;

// An n x n tri3 square has 3n^2 + 2n edges, 4n of them on the boundary: the rest are shared by two
// triangles, so the dual graph has 2 (3n^2 - 2n) directed edges.
TEST(DualGraph, SquareHasOneEdgePerInteriorFacetBothWays) {
  const int n = 5;
  const Adjacency graph = dual_graph(unit_square_tri3(n));
  ASSERT_EQ(graph.size(), 2 * n * n);
  EXPECT_EQ(graph.items.size(), static_cast<std::size_t>(2 * (3 * n * n - 2 * n)));
  for (std::int32_t c = 0; c < graph.size(); ++c) {
    EXPECT_GE(graph.count(c), 1);
    EXPECT_LE(graph.count(c), 3);
    EXPECT_TRUE(std::is_sorted(graph.begin(c), graph.end(c)));
    for (const std::int32_t* d = graph.begin(c); d != graph.end(c); ++d) {
      EXPECT_NE(*d, c);
      EXPECT_TRUE(std::binary_search(graph.begin(*d), graph.end(*d), c)) << c << " -> " << *d;
    }
  }
}

// Kuhn cube: 6n^3 tets with 4 faces each; the boundary has 6 sides x n^2 squares x 2 triangles.
TEST(DualGraph, CubeCountsInteriorFaces) {
  const int n = 3;
  const Adjacency graph = dual_graph(unit_cube_tet4(n));
  const std::size_t faces = 4 * 6 * n * n * n, boundary = 6 * 2 * n * n;
  EXPECT_EQ(graph.items.size(), faces - boundary);  // each interior face counted from both sides
}

TEST(DualGraph, QuadraticMeshGivesTheLinearGraph) {
  const common::Mesh linear = unit_cube_tet4(2);
  const Adjacency p1 = dual_graph(linear);
  const Adjacency p2 = dual_graph(to_quadratic(linear));
  EXPECT_EQ(p1.offsets, p2.offsets);
  EXPECT_EQ(p1.items, p2.items);
}

TEST(DualGraph, RefusesAFacetSharedByThreeCells) {
  common::Mesh mesh;
  mesh.dim = 2;
  mesh.source = "fan.msh";
  mesh.x = {0, 0, 1, 0, 0.5, 1, 0.5, -1, 2, 2};
  mesh.cells = {0, 1, 2, 1, 0, 3, 0, 1, 4};  // edge 0-1 in three triangles
  try {
    dual_graph(mesh);
    ADD_FAILURE() << "expected fsi::common::Error";
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("fan.msh"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not manifold"), std::string::npos) << e.what();
  }
}

TEST(PartitionCells, OnePartNeedsNoMetis) {
  const auto part = partition_cells(unit_square_tri3(3), 1);
  EXPECT_EQ(part, std::vector<int>(18, 0));
}

TEST(PartitionCells, DeterministicNonEmptyPartsInRange) {
  for (const common::Mesh& mesh : {unit_square_tri3(8), unit_cube_tet4(3)}) {
    for (int parts = 2; parts <= 4; ++parts) {
      const auto first = partition_cells(mesh, parts);
      EXPECT_EQ(first, partition_cells(mesh, parts)) << "not deterministic";
      ASSERT_EQ(first.size(), static_cast<std::size_t>(mesh.num_cells()));
      std::vector<int> size(parts, 0);
      for (const int p : first) {
        ASSERT_GE(p, 0);
        ASSERT_LT(p, parts);
        ++size[p];
      }
      for (int p = 0; p < parts; ++p) {
        EXPECT_GT(size[p], 0) << mesh.source << ": part " << p << " of " << parts << " is empty";
      }
    }
  }
}

TEST(PartitionCells, RefusesZeroParts) {
  EXPECT_THROW(partition_cells(unit_square_tri3(2), 0), common::Error);
}

}  // namespace
}  // namespace fsi::test
